<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE world [
  <!ENTITY secret SYSTEM "file:///etc/passwd">
]>
<world name="&secret;">
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
