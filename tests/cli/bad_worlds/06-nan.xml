<world name="nan">
  <terrain>
    <flat length="2"/>
    <stairs count="3" rise="NaN" tread="0.3"/>
    <flat length="2"/>
  </terrain>
</world>
