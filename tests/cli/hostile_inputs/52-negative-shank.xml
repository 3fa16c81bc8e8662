<?xml version="1.0" encoding="UTF-8"?>
<world>
  <body shank="-0.4"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
