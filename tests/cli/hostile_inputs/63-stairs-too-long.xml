<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <flat length="2"/>
    <stairs count="10000" rise="0.1" tread="50"/>
  </terrain>
</world>
