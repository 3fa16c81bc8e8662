<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain startX="1e308">
    <flat length="4"/>
  </terrain>
</world>
