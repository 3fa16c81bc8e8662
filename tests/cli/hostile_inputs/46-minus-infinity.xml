<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <step rise="-INF"/>
    <flat length="2"/>
  </terrain>
</world>
