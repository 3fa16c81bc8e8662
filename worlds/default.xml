<?xml version="1.0" encoding="UTF-8"?>
<!-- The README's first walk (tools/demo.sh): a few steps on level ground, up four stairs, along a landing and
     over a low block. -->
<world name="default">
  <terrain>
    <flat length="2"/>
    <stairs count="4" rise="0.15" tread="0.32"/>
    <flat length="1.5"/>
    <block length="0.1" height="0.1"/>
    <flat length="1.5"/>
  </terrain>
  <route from="0.3" to="5.8"/>
</world>
