<world name="empty terrain">
  <body thigh="0.4"/>
  <terrain>
  </terrain>
</world>
