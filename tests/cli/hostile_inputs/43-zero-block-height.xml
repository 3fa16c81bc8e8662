<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <block length="0.2" height="0"/>
    <flat length="2"/>
  </terrain>
</world>
