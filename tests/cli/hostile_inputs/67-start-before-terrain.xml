<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="4"/>
  </terrain>
  <route from="-2" to="3"/>
</world>
