<?xml version="1.0" encoding="UTF-8"?>
<world>
  <motion fps="0.5"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
