<!-- uc9: the 9-DoF anthropomorphic head of Kim, Lau & Triesch (neck pan/tilt, two eyes pan/tilt, jaw, eyebrow, smile).
     Frame: x forward, y left, z up. Positive pan looks left, positive tilt looks up (tilt axes point along -y).
     Ranges are Table 1 of the paper, centred on straight ahead; face-joint ranges are plausible guesses.
     Each joint has one servo actuator named like its joint (its role). The servo's internal position loop is the
     affine "general" actuator: force = kp*ctrl - kp*q - kv*qdot, so the hobby_servo model (head.yaml) feeds ctrl = r + (kv/kp)*rdot
     and follow a slewed reference without lag. Eye cameras: 4 mm lens, 100 deg diagonal field of view, which for a
     4:3 image is fovy = 2*atan(tan(50 deg)*3/5) = 71.13 deg. Interocular distance 65 mm. -->
<mujoco model="uc9">
  <compiler angle="degree"/>
  <option timestep="0.001" integrator="Euler"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="4"/>
    <map znear="0.01" zfar="50"/>
  </visual>

  <default>
    <default class="uc9">
      <geom contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1"/>
      <joint type="hinge" limited="true" damping="0"/>
      <general ctrllimited="false" biastype="affine" gaintype="fixed"/>
      <default class="eye_servo">
        <joint armature="0.0002"/>
        <!-- kp = 20 N m/rad, kv = 2*sqrt(kp*armature): critically damped at about 50 Hz -->
        <general gainprm="20" biasprm="0 -20 -0.1265"/>
      </default>
      <default class="neck_servo">
        <joint armature="0.02"/>
        <general gainprm="400" biasprm="0 -400 -6.4"/>
      </default>
      <default class="face_servo">
        <joint armature="0.001"/>
        <general gainprm="20" biasprm="0 -20 -0.28"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="uc9_shell" rgba="0.82 0.80 0.76 1" specular="0.2"/>
    <material name="uc9_eye" rgba="0.95 0.95 0.95 1"/>
    <material name="uc9_iris" rgba="0.15 0.25 0.45 1"/>
    <material name="uc9_dark" rgba="0.2 0.2 0.22 1"/>
  </asset>

  <worldbody>
    <body name="uc9_base" pos="0 0 1.0" childclass="uc9">
      <geom name="uc9_base" type="cylinder" size="0.06 0.02" pos="0 0 -0.02" mass="2.0" material="uc9_dark"/>
      <body name="neck_pan" pos="0 0 0">
        <joint name="neck_pan" class="neck_servo" axis="0 0 1" range="-90 90"/>
        <geom name="neck_column" type="cylinder" size="0.025 0.03" pos="0 0 0.03" mass="0.3" material="uc9_dark"/>
        <body name="neck_tilt" pos="0 0 0.06">
          <joint name="neck_tilt" class="neck_servo" axis="0 -1 0" range="-20.1 20.1"/>
          <geom name="skull" type="ellipsoid" size="0.075 0.07 0.09" pos="-0.005 0 0.085" mass="1.2" material="uc9_shell"/>
          <body name="jaw" pos="0.02 0 0.035">
            <joint name="jaw" class="face_servo" axis="0 1 0" range="0 25"/>
            <geom name="jaw" type="box" size="0.035 0.045 0.012" pos="0.03 0 -0.012" mass="0.08" material="uc9_shell"/>
          </body>
          <body name="eyebrow" pos="0.055 0 0.145">
            <joint name="eyebrow" class="face_servo" axis="0 -1 0" range="-10 20"/>
            <geom name="brow_left" type="box" size="0.006 0.018 0.003" pos="0 0.0325 0" mass="0.01" material="uc9_dark"/>
            <geom name="brow_right" type="box" size="0.006 0.018 0.003" pos="0 -0.0325 0" mass="0.01" material="uc9_dark"/>
          </body>
          <body name="smile" pos="0.06 0 0.055">
            <joint name="smile" class="face_servo" axis="1 0 0" range="-20 20"/>
            <geom name="mouth" type="box" size="0.004 0.025 0.003" mass="0.01" material="uc9_dark"/>
          </body>
          <!-- Eyes sit in front of the shell so nothing of the head enters their field of view. -->
          <body name="left_eye_pan" pos="0.085 0.0325 0.11">
            <joint name="left_eye_pan" class="eye_servo" axis="0 0 1" range="-21.4 21.4"/>
            <inertial pos="0 0 0" mass="0.002" diaginertia="1e-7 1e-7 1e-7"/>
            <body name="left_eye_tilt" pos="0 0 0">
              <joint name="left_eye_tilt" class="eye_servo" axis="0 -1 0" range="-17.65 17.65"/>
              <geom name="left_eyeball" type="sphere" size="0.012" mass="0.015" material="uc9_eye"/>
              <geom name="left_iris" type="cylinder" size="0.005 0.001" pos="0.0115 0 0" zaxis="1 0 0" mass="0.0005" material="uc9_iris"/>
              <camera name="left_eye" pos="0.0135 0 0" xyaxes="0 -1 0 0 0 1" fovy="71.1335"/>
            </body>
          </body>
          <body name="right_eye_pan" pos="0.085 -0.0325 0.11">
            <joint name="right_eye_pan" class="eye_servo" axis="0 0 1" range="-18.95 18.95"/>
            <inertial pos="0 0 0" mass="0.002" diaginertia="1e-7 1e-7 1e-7"/>
            <body name="right_eye_tilt" pos="0 0 0">
              <joint name="right_eye_tilt" class="eye_servo" axis="0 -1 0" range="-16.7 16.7"/>
              <geom name="right_eyeball" type="sphere" size="0.012" mass="0.015" material="uc9_eye"/>
              <geom name="right_iris" type="cylinder" size="0.005 0.001" pos="0.0115 0 0" zaxis="1 0 0" mass="0.0005" material="uc9_iris"/>
              <camera name="right_eye" pos="0.0135 0 0" xyaxes="0 -1 0 0 0 1" fovy="71.1335"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>


  <actuator>
    <general name="neck_pan" joint="neck_pan" class="neck_servo"/>
    <general name="neck_tilt" joint="neck_tilt" class="neck_servo"/>
    <general name="left_eye_pan" joint="left_eye_pan" class="eye_servo"/>
    <general name="left_eye_tilt" joint="left_eye_tilt" class="eye_servo"/>
    <general name="right_eye_pan" joint="right_eye_pan" class="eye_servo"/>
    <general name="right_eye_tilt" joint="right_eye_tilt" class="eye_servo"/>
    <general name="jaw" joint="jaw" class="face_servo"/>
    <general name="eyebrow" joint="eyebrow" class="face_servo"/>
    <general name="smile" joint="smile" class="face_servo"/>
  </actuator>
</mujoco>
