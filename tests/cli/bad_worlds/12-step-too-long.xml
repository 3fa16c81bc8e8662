<world name="step too long">
  <body stepLength="2.5"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
