<?xml version="1.0" encoding="UTF-8"?>
<!-- Up a 3 m ramp rising 0.65 m (12.2 degrees), 2 m of level ground, down the same ramp: the feet pitched to
     the slope (issue 14 item 2). -->
<world name="ramp">
  <terrain>
    <flat length="2"/>
    <ramp length="3" rise="0.65"/>
    <flat length="2"/>
    <ramp length="3" rise="-0.65"/>
    <flat length="2"/>
  </terrain>
  <route from="0.3" to="11.4"/>
</world>
