<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="4"/>
  </terrain>
  <route from="0.3" to="3.5"/>
  <input at="1" goal="-50"/>
</world>
