<?xml version="1.0" encoding="UTF-8"?>
<world>
  <!-- í € surrogate, À¯ overlong -->
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
