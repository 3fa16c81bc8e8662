<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE world PUBLIC "-//stride//world//EN" "http://www.example.com/world.dtd">
<world>
  <terrain>
    <flat length="4"/>
  </terrain>
</world>
