<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="1,5"/>
  </terrain>
</world>
