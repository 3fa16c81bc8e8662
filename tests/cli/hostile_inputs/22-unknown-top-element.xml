<?xml version="1.0" encoding="UTF-8"?>
<world>
  <camera fov="60"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
