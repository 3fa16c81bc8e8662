<world name="route outside the terrain">
  <terrain>
    <flat length="4"/>
  </terrain>
  <route from="0.3" to="9"/>
</world>
