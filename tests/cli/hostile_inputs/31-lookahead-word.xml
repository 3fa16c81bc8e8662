<?xml version="1.0" encoding="UTF-8"?>
<world>
  <planner lookahead="three"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
