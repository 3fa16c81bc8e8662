<world name="knee range">
  <body
      kneeMax="200"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
