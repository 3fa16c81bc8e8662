<?xml version="1.0" encoding="UTF-8"?>
<world name="stairs & steps">
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
