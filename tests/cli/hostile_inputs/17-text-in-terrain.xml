<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    walk here
    <flat length="4"/>
  </terrain>
</world>
