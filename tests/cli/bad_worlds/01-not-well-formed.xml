<world name="broken">
  <terrain>
    <flat length="2"/>
  </terain>
</world>
