<?xml version="1.0" encoding="UTF-8"?>
<!-- A long course of everything: stairs up and down, a kerb, blocks, gaps, a ramp-like profile, and the user
     slowing down and speeding up on the way. -->
<world name="mixed">
  <planner lookahead="3" search="paper"/>
  <terrain width="1.6">
    <flat length="2"/>
    <stairs count="4" rise="0.15" tread="0.32"/>
    <flat length="1.5"/>
    <block length="0.1" height="0.1"/>
    <flat length="1.2"/>
    <gap length="0.3"/>
    <flat length="1.2"/>
    <stairs count="4" rise="-0.15" tread="0.32"/>
    <flat length="1.5"/>
    <step rise="0.12"/>
    <flat length="1.5"/>
    <profile points="0 0  0.8 0  0.8 0.1  1.6 0.1  1.6 0.2  2.4 0.2"/>
    <flat length="1"/>
    <step rise="-0.2"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="16.7"/>
  <input at="4" speed="1.0"/>
  <input at="9" speed="1.3" stepLength="0.7"/>
</world>
