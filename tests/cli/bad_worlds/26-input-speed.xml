<world name="input speed out of range">
  <terrain>
    <flat length="6"/>
  </terrain>
  <input at="1"
         speed="12"/>
</world>
