<world name="profile x decreases">
  <terrain>
    <flat length="2"/>
    <profile points="0 0  1 0  0.5 0.2  2 0.2"/>
  </terrain>
</world>
