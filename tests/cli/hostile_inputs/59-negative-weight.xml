<?xml version="1.0" encoding="UTF-8"?>
<world>
  <planner>
    <weights climb="-1"/>
  </planner>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
