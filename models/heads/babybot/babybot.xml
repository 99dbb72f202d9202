<!-- babybot: the 5-DoF head of Metta, Gasteratos & Sandini on its rotating torso. Head joints: neck_pan (q1),
     neck_tilt (q2), eye_tilt (q3, both eyes on one platform), right_eye_pan (q4), left_eye_pan (q5). The torso_yaw
     hinge is not a head joint: no controller drives it; a scenario turns it (the disturbance the VOR cancels).
     Frame: x forward, y left, z up. Positive pan looks left, positive tilt looks up (tilt axes point along -y).
     The paper gives no dimensions: the baseline (0.10 m), neck length and the 60 deg field of view are ours.
     DC motors through harmonic drives (no backlash): each head joint's motor loop is a stiff affine actuator
     (force = kp*ctrl - kp*q - kv*qdot) following the dc_velocity drive's integrated reference (head.yaml), whose
     encoder reads the position. A 3-axis gyro sits on the head (site imu), read by gazelab at its own rate. -->
<mujoco model="babybot">
  <compiler angle="degree"/>
  <option timestep="0.001" integrator="Euler"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="4"/>
    <map znear="0.01" zfar="50"/>
  </visual>

  <default>
    <default class="babybot">
      <geom contype="0" conaffinity="0" rgba="0.35 0.38 0.42 1"/>
      <joint type="hinge" limited="true" damping="0"/>
      <general ctrllimited="false" biastype="affine" gaintype="fixed"/>
      <default class="eye_motor">
        <joint armature="0.001"/>
        <!-- kp = 40 N m/rad, kv = 2*sqrt(kp*armature): critically damped at 200 rad/s -->
        <general gainprm="40" biasprm="0 -40 -0.4"/>
      </default>
      <default class="neck_motor">
        <joint armature="0.02"/>
        <general gainprm="400" biasprm="0 -400 -5.66"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="babybot_shell" rgba="0.30 0.33 0.38 1" specular="0.2"/>
    <material name="babybot_lens" rgba="0.05 0.05 0.06 1"/>
  </asset>

  <worldbody>
    <body name="babybot_base" pos="0 0 0.98" childclass="babybot">
      <geom name="babybot_base" type="cylinder" size="0.12 0.02" pos="0 0 0.02" mass="3"/>
      <body name="torso" pos="0 0 0.04">
        <!-- The torso's rotation: set kinematically by a scenario's disturbance (no actuator). -->
        <joint name="torso_yaw" axis="0 0 1" range="-90 90" armature="0.5"/>
        <geom name="torso" type="box" size="0.08 0.14 0.12" pos="0 0 0.12" material="babybot_shell" mass="4"/>
        <body name="neck" pos="0 0 0.26">
          <joint name="neck_pan" class="neck_motor" axis="0 0 1" range="-70 70"/>
          <geom name="neck" type="cylinder" size="0.03 0.03" pos="0 0 0.03" mass="0.4"/>
          <body name="head" pos="0 0 0.07">
            <joint name="neck_tilt" class="neck_motor" axis="0 -1 0" range="-35 35"/>
            <geom name="head_plate" type="box" size="0.06 0.09 0.01" pos="0 0 0.01" material="babybot_shell" mass="0.5"/>
            <site name="imu" pos="0 0 0.02" size="0.01"/>
            <body name="eye_platform" pos="0.05 0 0.06">
              <joint name="eye_tilt" class="eye_motor" axis="0 -1 0" range="-35 35"/>
              <geom name="eye_platform" type="box" size="0.02 0.08 0.005" mass="0.1"/>
              <body name="right_eye" pos="0 -0.05 0.03">
                <joint name="right_eye_pan" class="eye_motor" axis="0 0 1" range="-40 40"/>
                <geom name="right_eye" type="cylinder" size="0.015 0.02" zaxis="1 0 0" mass="0.05"/>
                <geom name="right_lens" type="cylinder" size="0.008 0.002" pos="0.021 0 0" zaxis="1 0 0" material="babybot_lens"/>
                <camera name="right_eye" pos="0.024 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
              </body>
              <body name="left_eye" pos="0 0.05 0.03">
                <joint name="left_eye_pan" class="eye_motor" axis="0 0 1" range="-40 40"/>
                <geom name="left_eye" type="cylinder" size="0.015 0.02" zaxis="1 0 0" mass="0.05"/>
                <geom name="left_lens" type="cylinder" size="0.008 0.002" pos="0.021 0 0" zaxis="1 0 0" material="babybot_lens"/>
                <camera name="left_eye" pos="0.024 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="neck_pan" joint="neck_pan" class="neck_motor"/>
    <general name="neck_tilt" joint="neck_tilt" class="neck_motor"/>
    <general name="eye_tilt" joint="eye_tilt" class="eye_motor"/>
    <general name="right_eye_pan" joint="right_eye_pan" class="eye_motor"/>
    <general name="left_eye_pan" joint="left_eye_pan" class="eye_motor"/>
  </actuator>

  <sensor>
    <gyro name="imu_gyro" site="imu"/>
  </sensor>
</mujoco>
