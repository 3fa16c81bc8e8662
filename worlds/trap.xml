<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's trap (Fig. 18/19): a narrow, low ledge (15 cm high, x 1.5 to 2.0) before a step too high to
     climb from most of it (35 cm more). Walking without look-ahead (lookahead 1) takes the nearest good-looking
     foothold on the ledge, from which the next step cannot go on, and is stuck; planning three steps ahead (the
     default here) places the feet so that the climb works. -->
<world name="trap">
  <planner lookahead="3" search="paper"/>
  <terrain>
    <flat length="1.5"/>
    <step rise="0.15"/>
    <flat length="0.5"/>
    <step rise="0.35"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="3.7"/>
</world>
