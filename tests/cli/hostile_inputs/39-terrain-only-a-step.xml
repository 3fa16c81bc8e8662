<?xml version="1.0" encoding="UTF-8"?>
<world>
  <terrain>
    <step rise="0.2"/>
  </terrain>
</world>
