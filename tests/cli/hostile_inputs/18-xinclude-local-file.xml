<?xml version="1.0" encoding="UTF-8"?>
<world xmlns:xi="http://www.w3.org/2001/XInclude">
  <xi:include href="/etc/passwd" parse="text"/>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
