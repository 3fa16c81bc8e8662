<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <ramp length="0.5" rise="0.9"/>
    <flat length="2"/>
  </terrain>
</world>
