<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <profile points="a b c d"/>
  </terrain>
</world>
