<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's trap (Fig. 18/19): a narrow, low ledge (x 2.0 to 2.36, 20 cm below the start) before a platform
     40 cm above the ledge: too high to climb from it, but one long step up from the start. Walking without
     look-ahead (lookahead 1) takes the nearest good-looking foothold, on the ledge, from which no step goes on,
     and is stuck; planning three steps ahead (the default here) steps over the ledge. -->
<world name="trap">
  <planner lookahead="3" search="paper"/>
  <terrain>
    <flat length="2"/>
    <step rise="-0.2"/>
    <flat length="0.36"/>
    <step rise="0.4"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="4.0"/>
</world>
