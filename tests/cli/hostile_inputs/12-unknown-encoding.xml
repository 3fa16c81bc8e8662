<?xml version="1.0" encoding="x-no-such-encoding"?>
<world>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
