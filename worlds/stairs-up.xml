<?xml version="1.0" encoding="UTF-8"?>
<!-- Up a flight of eight 15 cm risers with 30 cm treads: the paper's Fig. 16. -->
<world name="stairs-up">
  <terrain>
    <flat length="2"/>
    <stairs count="8" rise="0.15" tread="0.30"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="5.9"/>
</world>
