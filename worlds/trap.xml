<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's trap (Fig. 18/19): a narrow, low ledge (12 cm high, x 1.8 to 2.2) before a step too high to
     climb from most of it (35 cm). Walking without look-ahead (lookahead 1) puts a foot
     on the ledge where the next step cannot go on, and is stuck; planning three steps ahead (the default here)
     places that foot where the climb works. -->
<world name="trap">
  <planner lookahead="3" search="paper"/>
  <terrain>
    <flat length="1.8"/>
    <step rise="0.12"/>
    <flat length="0.4"/>
    <step rise="0.35"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="3.7"/>
</world>
