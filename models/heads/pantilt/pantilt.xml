<!-- pantilt: a 2-DoF pan-tilt camera on a post, one pinhole camera, two position servos. A head defined by its
     files alone (head.yaml, this MJCF, pantilt.urdf): no C++ names it.
     Frame: x forward, y left, z up. Positive pan looks left, positive tilt looks up (the tilt axis points along -y).
     Each joint has a position actuator named like the joint: force = kp*ctrl - kp*q - kv*qdot, so the hobby_servo
     model feeds ctrl = r + (kv/kp)*rdot and follows its slewed reference without lag. -->
<mujoco model="pantilt">
  <compiler angle="degree"/>
  <option timestep="0.001" integrator="Euler"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="4"/>
    <map znear="0.01" zfar="50"/>
  </visual>

  <default>
    <default class="pantilt">
      <geom contype="0" conaffinity="0" rgba="0.3 0.3 0.32 1"/>
      <joint type="hinge" limited="true" damping="0" armature="0.002"/>
      <!-- kp = 40 N m/rad, kv = 2*sqrt(kp*armature): critically damped -->
      <general ctrllimited="false" biastype="affine" gaintype="fixed" gainprm="40" biasprm="0 -40 -0.566"/>
    </default>
  </default>

  <worldbody>
    <body name="pantilt_post" pos="0 0 0.9" childclass="pantilt">
      <geom name="pantilt_post" type="cylinder" size="0.02 0.05" pos="0 0 0.05" mass="0.5"/>
      <body name="pan" pos="0 0 0.1">
        <joint name="pan" axis="0 0 1" range="-60 60"/>
        <geom name="pan_yoke" type="box" size="0.02 0.035 0.01" mass="0.05"/>
        <body name="tilt" pos="0 0 0.03">
          <joint name="tilt" axis="0 -1 0" range="-40 40"/>
          <geom name="camera_body" type="box" size="0.03 0.025 0.02" mass="0.08"/>
          <camera name="cam" pos="0.031 0 0" xyaxes="0 -1 0 0 0 1" fovy="50"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="pan" joint="pan" class="pantilt"/>
    <general name="tilt" joint="tilt" class="pantilt"/>
  </actuator>
</mujoco>
