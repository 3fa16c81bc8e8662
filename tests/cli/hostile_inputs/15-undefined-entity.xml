<?xml version="1.0" encoding="UTF-8"?>
<world name="&nosuch;">
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
