<?xml version="1.0" encoding="UTF-8"?>
<world>
  <planner timeBudget="1e308"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
