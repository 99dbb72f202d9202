<?xml version="1.0"?>
<!-- babybot: hardware description of models/heads/babybot/babybot.xml (same joints and limits; check refuses a
     disagreement). Velocity limits: eyes 600 deg/s, eye tilt 500 deg/s, neck 90 deg/s (head.yaml says why). -->
<robot name="babybot">
  <link name="world"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="babybot_base"/><origin xyz="0 0 0.98"/></joint>
  <link name="babybot_base"><inertial><mass value="3"/><inertia ixx="0.01" iyy="0.01" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="torso_yaw" type="revolute"><parent link="babybot_base"/><child link="torso"/><origin xyz="0 0 0.04"/><axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3.14" effort="5.0"/></joint>
  <link name="torso"><inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="neck_pan" type="revolute"><parent link="torso"/><child link="neck"/><origin xyz="0 0 0.26"/><axis xyz="0 0 1"/>
    <limit lower="-1.221730" upper="1.221730" velocity="1.57" effort="5.0"/></joint>
  <link name="neck"><inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="neck_tilt" type="revolute"><parent link="neck"/><child link="head"/><origin xyz="0 0 0.07"/><axis xyz="0 -1 0"/>
    <limit lower="-0.610865" upper="0.610865" velocity="1.57" effort="5.0"/></joint>
  <link name="head"><inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="eye_tilt" type="revolute"><parent link="head"/><child link="eye_platform"/><origin xyz="0.05 0 0.06"/><axis xyz="0 -1 0"/>
    <limit lower="-0.610865" upper="0.610865" velocity="8.73" effort="5.0"/></joint>
  <link name="eye_platform"><inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="right_eye_pan" type="revolute"><parent link="eye_platform"/><child link="right_eye"/><origin xyz="0 -0.05 0.03"/><axis xyz="0 0 1"/>
    <limit lower="-0.698132" upper="0.698132" velocity="10.47" effort="5.0"/></joint>
  <link name="right_eye"><inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="left_eye_pan" type="revolute"><parent link="eye_platform"/><child link="left_eye"/><origin xyz="0 0.05 0.03"/><axis xyz="0 0 1"/>
    <limit lower="-0.698132" upper="0.698132" velocity="10.47" effort="5.0"/></joint>
  <link name="left_eye"><inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
