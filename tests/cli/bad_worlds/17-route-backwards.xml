<world name="route backwards">
  <terrain>
    <flat length="4"/>
  </terrain>
  <route from="3" to="1"/>
</world>
