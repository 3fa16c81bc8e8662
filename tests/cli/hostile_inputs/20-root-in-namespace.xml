<?xml version="1.0" encoding="UTF-8"?>
<world xmlns="http://example.com/not-stride">
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
