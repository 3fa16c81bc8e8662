<?xml version="1.0" encoding="UTF-8"?>
<!-- Down a flight of eight 15 cm risers with 30 cm treads: the paper's Fig. 17 (pelvis line - line - arc). -->
<world name="stairs-down">
  <terrain startHeight="1.2">
    <flat length="2"/>
    <stairs count="8" rise="-0.15" tread="0.30"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="5.9"/>
</world>
