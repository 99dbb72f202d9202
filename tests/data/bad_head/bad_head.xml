<mujoco model="bad_head">
  <worldbody>
    <body name="neck_pan">
      <joint name="neck_pan" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.05" colour="1 0 0 1"/>
    </body>
  </worldbody>
</mujoco>
