<?xml version="1.0" encoding="UTF-8"?>
<!-- Gaps in the ground to step across: 20, 30 and 35 cm. A foot may swing over a gap but never stand in it. -->
<world name="gaps">
  <terrain>
    <flat length="2"/>
    <gap length="0.2"/>
    <flat length="1.5"/>
    <gap length="0.3"/>
    <flat length="1.5"/>
    <gap length="0.35"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="7.3"/>
</world>
