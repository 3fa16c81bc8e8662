<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE world [
  <!ENTITY % remote SYSTEM "file:///etc/passwd">
  %remote;
]>
<world>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
