<world name="zero fps">
  <motion fps="0"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
