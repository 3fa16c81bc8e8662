<world name="unknown element">
  <terrain>
    <flat length="2"/>
    <slide length="1" rise="0.2"/>
  </terrain>
</world>
