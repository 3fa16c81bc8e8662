<world name="infinity">
  <terrain>
    <flat length="2"/>
    <stairs count="3" rise="0.15" tread="INF"/>
  </terrain>
</world>
