<?xml version="1.0" encoding="UTF-8"?>
<!-- Level ground: the paper's Fig. 15 (pelvis arc - line - arc). -->
<world name="flat">
  <terrain>
    <flat length="6"/>
  </terrain>
  <route from="0.5" to="5.3"/>
</world>
