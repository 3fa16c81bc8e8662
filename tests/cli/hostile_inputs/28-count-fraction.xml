<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <stairs count="2.5" rise="0.15" tread="0.3"/>
    <flat length="2"/>
  </terrain>
</world>
