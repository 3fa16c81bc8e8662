<?xml version="1.0" encoding="UTF-8"?>
<world>
  <planner nodeBudget="0"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
