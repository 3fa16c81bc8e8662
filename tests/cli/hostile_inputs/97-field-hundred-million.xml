<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <heightField xDimension="10000" yDimension="10000" xSpacing="0.5" ySpacing="0.5"
                 heights="0 0 0 0"/>
  </terrain>
  <path>
    <point x="0" y="0"/>
    <point x="8" y="0"/>
  </path>
</world>
