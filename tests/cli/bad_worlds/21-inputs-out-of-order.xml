<world name="inputs out of order">
  <terrain>
    <flat length="6"/>
  </terrain>
  <input at="3" speed="1.0"/>
  <input at="1" speed="1.2"/>
</world>
