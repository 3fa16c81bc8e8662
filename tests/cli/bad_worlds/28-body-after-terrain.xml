<world name="body after terrain">
  <terrain>
    <flat length="4"/>
  </terrain>
  <body thigh="0.4"/>
</world>
