<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="nan"/>
  </terrain>
</world>
