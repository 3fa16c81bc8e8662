<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <stairs count="99999999999999999999999" rise="0.15" tread="0.3"/>
    <flat length="2"/>
  </terrain>
</world>
