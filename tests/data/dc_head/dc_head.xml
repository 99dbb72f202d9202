<!-- A one-joint test head: a turntable on a DC velocity drive, behind a stiff position actuator. -->
<mujoco model="dc_head">
  <compiler angle="degree"/>
  <option timestep="0.001" integrator="Euler"/>
  <visual><global offwidth="320" offheight="240"/></visual>
  <worldbody>
    <body name="dc_base" pos="0 0 0.9">
      <body name="yaw">
        <joint name="yaw" type="hinge" axis="0 0 1" range="-120 120" limited="true" armature="0.01"/>
        <geom type="box" size="0.05 0.05 0.02" mass="0.5" contype="0" conaffinity="0"/>
        <camera name="cam" pos="0.06 0 0.05" xyaxes="0 -1 0 0 0 1" fovy="50"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="yaw" joint="yaw" biastype="affine" gaintype="fixed" gainprm="100" biasprm="0 -100 -2"/>
  </actuator>
</mujoco>
