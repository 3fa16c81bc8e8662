<?xml version="1.0" encoding="UTF-8"?>
<world>
  <route from="0.3" to="3"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
