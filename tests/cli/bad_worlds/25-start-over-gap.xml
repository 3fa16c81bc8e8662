<world name="start over a gap">
  <terrain>
    <flat length="1"/>
    <gap length="1"/>
    <flat length="2"/>
  </terrain>
  <route from="1.5" to="3.5"/>
</world>
