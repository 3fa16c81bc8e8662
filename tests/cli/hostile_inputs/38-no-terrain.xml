<?xml version="1.0" encoding="UTF-8"?>
<world>
  <body speed="1.2"/>
</world>
