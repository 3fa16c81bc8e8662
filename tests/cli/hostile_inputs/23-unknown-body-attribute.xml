<?xml version="1.0" encoding="UTF-8"?>
<world>
  <body height="1.8"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
