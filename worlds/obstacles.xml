<?xml version="1.0" encoding="UTF-8"?>
<!-- Low blocks lying across the path, to be stepped over (or onto, where the planner finds that better). -->
<world name="obstacles">
  <terrain>
    <flat length="2"/>
    <block length="0.1" height="0.1"/>
    <flat length="1.5"/>
    <block length="0.2" height="0.15"/>
    <flat length="1.5"/>
    <block length="0.08" height="0.2"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="7"/>
</world>
