<world name="unknown search">
  <planner search="greedy"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
