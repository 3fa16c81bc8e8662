<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <flat length="1"/>
    <ramp length="3" rise="NaN"/>
    <flat length="2"/>
  </terrain>
</world>
