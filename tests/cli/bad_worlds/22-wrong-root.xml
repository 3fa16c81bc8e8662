<scene name="not a world">
  <terrain>
    <flat length="4"/>
  </terrain>
</scene>
