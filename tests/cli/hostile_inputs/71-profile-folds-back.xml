<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <profile points="0 0  1 0  0.5 0.2  2 0.2"/>
  </terrain>
</world>
