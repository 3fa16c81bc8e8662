<world name="profile with an odd count">
  <terrain>
    <flat length="2"/>
    <profile points="0 0  1 0  2"/>
  </terrain>
</world>
