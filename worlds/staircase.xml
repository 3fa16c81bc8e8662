<?xml version="1.0" encoding="UTF-8"?>
<!-- Up a flight, across a landing, down a flight: six 15 cm risers with 30 cm treads each way. -->
<world name="staircase">
  <planner lookahead="3" search="paper"/>
  <terrain width="1.4">
    <flat length="2"/>
    <stairs count="6" rise="0.15" tread="0.30"/>
    <flat length="1.2"/>
    <stairs count="6" rise="-0.15" tread="0.30"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="8.4"/>
</world>
