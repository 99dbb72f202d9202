<?xml version="1.0"?>
<robot name="bad_head">
  <link name="world"/>
</robot>
