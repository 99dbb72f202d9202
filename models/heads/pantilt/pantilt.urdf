<?xml version="1.0"?>
<!-- pantilt: hardware description of models/heads/pantilt/pantilt.xml (same joints and limits; check refuses a
     disagreement). Velocity limits are the servos' no-load speeds. -->
<robot name="pantilt">
  <link name="world"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="pantilt_post"/><origin xyz="0 0 0.9"/></joint>
  <link name="pantilt_post"><inertial><mass value="0.5"/><origin xyz="0 0 0.05"/><inertia ixx="0.0005" iyy="0.0005" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="pan" type="revolute"><parent link="pantilt_post"/><child link="pan"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1.047198" upper="1.047198" velocity="5.235988" effort="1.0"/></joint>
  <link name="pan"><inertial><mass value="0.05"/><inertia ixx="0.00002" iyy="0.00001" izz="0.00002" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="tilt" type="revolute"><parent link="pan"/><child link="tilt"/><origin xyz="0 0 0.03"/><axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="0.698132" velocity="5.235988" effort="1.0"/></joint>
  <link name="tilt"><inertial><mass value="0.08"/><inertia ixx="0.00003" iyy="0.00003" izz="0.00003" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
