<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <gap length="-0.5"/>
    <flat length="2"/>
  </terrain>
</world>
