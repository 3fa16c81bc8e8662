<world name="lookahead out of range">
  <planner lookahead="9"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
