<world name="not a number">
  <body thigh="long"/>
  <terrain>
    <flat length="2"/>
  </terrain>
</world>
