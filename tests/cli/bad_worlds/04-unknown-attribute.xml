<world name="unknown attribute">
  <terrain>
    <flat length="2" colour="red"/>
  </terrain>
</world>
