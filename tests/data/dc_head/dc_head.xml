<!-- A test head: a turntable on a DC velocity drive (behind a stiff position actuator) carrying a servo-tilted camera. -->
<mujoco model="dc_head">
  <compiler angle="degree"/>
  <option timestep="0.001" integrator="Euler"/>
  <visual><global offwidth="320" offheight="240"/></visual>
  <worldbody>
    <body name="dc_base" pos="0 0 0.9">
      <body name="yaw">
        <joint name="yaw" type="hinge" axis="0 0 1" range="-120 120" limited="true" armature="0.01"/>
        <geom type="box" size="0.05 0.05 0.02" mass="0.5" contype="0" conaffinity="0"/>
        <body name="pitch" pos="0 0 0.05">
          <joint name="pitch" type="hinge" axis="0 -1 0" range="-30 30" limited="true" armature="0.002"/>
          <geom type="box" size="0.02 0.02 0.02" mass="0.05" contype="0" conaffinity="0"/>
          <camera name="cam" pos="0.03 0 0" xyaxes="0 -1 0 0 0 1" fovy="50"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="yaw" joint="yaw" biastype="affine" gaintype="fixed" gainprm="100" biasprm="0 -100 -2"/>
    <general name="pitch" joint="pitch" biastype="affine" gaintype="fixed" gainprm="40" biasprm="0 -40 -0.566"/>
  </actuator>
</mujoco>
