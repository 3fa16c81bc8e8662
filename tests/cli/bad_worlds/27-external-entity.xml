<?xml version="1.0"?>
<!DOCTYPE world SYSTEM "http://127.0.0.1:9/world.dtd">
<world name="external">
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
