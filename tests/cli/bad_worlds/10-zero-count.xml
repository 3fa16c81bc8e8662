<world name="zero count">
  <terrain>
    <flat length="2"/>
    <stairs count="0" rise="0.15" tread="0.3"/>
  </terrain>
</world>
