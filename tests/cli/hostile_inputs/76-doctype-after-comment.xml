<?xml version="1.0" encoding="UTF-8"?>
<!-- a comment first
     over two lines -->
<!DOCTYPE world SYSTEM "https://www.example.com/world.dtd">
<world>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
