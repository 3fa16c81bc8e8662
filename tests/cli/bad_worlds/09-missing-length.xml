<world name="missing length">
  <terrain>
    <flat length="2"/>
    <gap/>
    <flat length="2"/>
  </terrain>
</world>
