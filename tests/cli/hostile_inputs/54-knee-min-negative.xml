<?xml version="1.0" encoding="UTF-8"?>
<world>
  <body kneeMin="-10"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
