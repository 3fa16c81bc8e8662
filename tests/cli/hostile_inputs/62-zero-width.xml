<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain width="0">
    <flat length="4"/>
  </terrain>
</world>
