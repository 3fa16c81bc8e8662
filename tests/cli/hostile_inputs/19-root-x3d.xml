<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Immersive">
  <Scene/>
</X3D>
