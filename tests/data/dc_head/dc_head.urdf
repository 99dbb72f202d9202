<?xml version="1.0"?>
<robot name="dc_head">
  <link name="world"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="dc_base"/><origin xyz="0 0 0.9"/></joint>
  <link name="dc_base"/>
  <joint name="yaw" type="revolute"><parent link="dc_base"/><child link="yaw"/><axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" velocity="1.570796" effort="5.0"/></joint>
  <link name="yaw"/>
  <joint name="pitch" type="revolute"><parent link="yaw"/><child link="pitch"/><axis xyz="0 -1 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="5.235988" effort="1.0"/></joint>
  <link name="pitch"/>
</robot>
