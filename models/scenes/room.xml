<!-- A lit room around the head: checkered floor, textured walls, a table under the head. Builtin textures only.
     Lights are directional and cast no shadows: shadows cost most of a frame on a software renderer. -->
<mujoco model="room">
  <visual>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <asset>
    <texture name="room_floor" type="2d" builtin="checker" rgb1="0.55 0.50 0.45" rgb2="0.35 0.32 0.30" width="256" height="256"/>
    <material name="room_floor" texture="room_floor" texrepeat="8 8" texuniform="false" reflectance="0"/>
    <texture name="room_wall" type="2d" builtin="checker" rgb1="0.62 0.66 0.72" rgb2="0.50 0.54 0.60" width="256" height="256" mark="edge" markrgb="0.3 0.3 0.35"/>
    <material name="room_wall" texture="room_wall" texrepeat="3 6" reflectance="0"/>
    <material name="room_table" rgba="0.45 0.32 0.22 1"/>
  </asset>
  <worldbody>
    <light name="room_key" directional="true" pos="0 0 3" dir="0.4 0.3 -1" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1" castshadow="false"/>
    <light name="room_fill" directional="true" pos="0 0 3" dir="0.5 -0.5 -0.5" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false"/>
    <geom name="room_floor" type="box" size="3.5 3.5 0.01" pos="0 0 -0.01" material="room_floor" contype="0" conaffinity="0"/>
    <geom name="room_wall_front" type="box" size="1.75 3.5 0.02" pos="3.5 0 1.75" zaxis="-1 0 0" material="room_wall" contype="0" conaffinity="0"/>
    <geom name="room_wall_back" type="box" size="1.75 3.5 0.02" pos="-3.5 0 1.75" zaxis="1 0 0" material="room_wall" contype="0" conaffinity="0"/>
    <geom name="room_wall_left" type="box" size="3.5 1.75 0.02" pos="0 3.5 1.75" zaxis="0 -1 0" material="room_wall" contype="0" conaffinity="0"/>
    <geom name="room_wall_right" type="box" size="3.5 1.75 0.02" pos="0 -3.5 1.75" zaxis="0 1 0" material="room_wall" contype="0" conaffinity="0"/>
    <geom name="room_ceiling" type="box" size="3.5 3.5 0.02" pos="0 0 3.5" rgba="0.85 0.85 0.82 1" contype="0" conaffinity="0"/>
    <geom name="room_table" type="box" size="0.4 0.5 0.49" pos="0 0 0.49" material="room_table" contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
