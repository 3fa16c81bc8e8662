<world name="negative length">
  <terrain>
    <flat length="2"/>
    <flat length="-1.5"/>
  </terrain>
</world>
