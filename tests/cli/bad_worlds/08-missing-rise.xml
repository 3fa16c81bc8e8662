<world name="missing rise">
  <terrain>
    <flat length="2"/>
    <stairs count="3" tread="0.3"/>
    <flat length="2"/>
  </terrain>
</world>
