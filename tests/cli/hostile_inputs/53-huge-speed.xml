<?xml version="1.0" encoding="UTF-8"?>
<world>
  <body speed="1e308"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
