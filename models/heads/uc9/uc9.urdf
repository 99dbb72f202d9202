<?xml version="1.0"?>
<!-- uc9: the 9-DoF anthropomorphic head, hardware description. Same joints, limits and frames as
     models/heads/uc9/uc9.xml (a test keeps them in agreement). Velocity limits are the servos' no-load speeds. -->
<robot name="uc9">
  <link name="world"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="uc9_base"/><origin xyz="0 0 1.0"/></joint>
  <link name="uc9_base"><inertial><mass value="2.0"/><origin xyz="0 0 -0.02"/><inertia ixx="0.0019" iyy="0.0019" izz="0.0036" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="neck_pan" type="revolute"><parent link="uc9_base"/><child link="neck_pan"/><origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3.490659" effort="6.0"/></joint>
  <link name="neck_pan"><inertial><mass value="0.3"/><inertia ixx="0.00032" iyy="0.00032" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="neck_tilt" type="revolute"><parent link="neck_pan"/><child link="neck_tilt"/><origin xyz="0 0 0.06"/><axis xyz="0 -1 0"/>
    <limit lower="-0.350811" upper="0.350811" velocity="2.617994" effort="6.0"/></joint>
  <link name="neck_tilt"><inertial><mass value="1.2"/><inertia ixx="0.0036" iyy="0.0033" izz="0.0026" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="jaw" type="revolute"><parent link="neck_tilt"/><child link="jaw"/><origin xyz="0.02 0 0.035"/><axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="0.436332" velocity="5.235988" effort="0.5"/></joint>
  <link name="jaw"><inertial><mass value="0.08"/><inertia ixx="0.00006" iyy="0.00004" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="eyebrow" type="revolute"><parent link="neck_tilt"/><child link="eyebrow"/><origin xyz="0.055 0 0.145"/><axis xyz="0 -1 0"/>
    <limit lower="-0.174533" upper="0.349066" velocity="5.235988" effort="0.5"/></joint>
  <link name="eyebrow"><inertial><mass value="0.02"/><inertia ixx="0.000003" iyy="0.000001" izz="0.000003" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="smile" type="revolute"><parent link="neck_tilt"/><child link="smile"/><origin xyz="0.06 0 0.055"/><axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.349066" velocity="5.235988" effort="0.5"/></joint>
  <link name="smile"><inertial><mass value="0.01"/><inertia ixx="0.000002" iyy="0.000001" izz="0.000002" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="left_eye_pan" type="revolute"><parent link="neck_tilt"/><child link="left_eye_pan"/><origin xyz="0.085 0.0325 0.11"/><axis xyz="0 0 1"/>
    <limit lower="-0.373500" upper="0.373500" velocity="7.853982" effort="0.3"/></joint>
  <link name="left_eye_pan"><inertial><mass value="0.002"/><inertia ixx="1e-7" iyy="1e-7" izz="1e-7" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="left_eye_tilt" type="revolute"><parent link="left_eye_pan"/><child link="left_eye_tilt"/><origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.308051" upper="0.308051" velocity="7.853982" effort="0.3"/></joint>
  <link name="left_eye_tilt"><inertial><mass value="0.0155"/><inertia ixx="9e-7" iyy="9e-7" izz="9e-7" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="right_eye_pan" type="revolute"><parent link="neck_tilt"/><child link="right_eye_pan"/><origin xyz="0.085 -0.0325 0.11"/><axis xyz="0 0 1"/>
    <limit lower="-0.330740" upper="0.330740" velocity="7.853982" effort="0.3"/></joint>
  <link name="right_eye_pan"><inertial><mass value="0.002"/><inertia ixx="1e-7" iyy="1e-7" izz="1e-7" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="right_eye_tilt" type="revolute"><parent link="right_eye_pan"/><child link="right_eye_tilt"/><origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.291470" upper="0.291470" velocity="7.853982" effort="0.3"/></joint>
  <link name="right_eye_tilt"><inertial><mass value="0.0155"/><inertia ixx="9e-7" iyy="9e-7" izz="9e-7" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
