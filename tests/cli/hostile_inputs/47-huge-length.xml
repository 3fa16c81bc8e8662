<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="1e308"/>
  </terrain>
</world>
