# ptz_stereo: the stereo rig of the PTZ nose-tracking paper: two PTZ cameras (EVI-D70 class: the paper's tilt range
# -10..45 deg exceeds the D30/D100's +-25) on a fixed bar, 0.30 m apart (the paper gives no baseline), each with its
# own pan, tilt and zoom; no neck. 640x480 at 25 Hz.
# Pan and tilt are the paper's identified plant G(s) = 2.38 / (0.84 s^2 + s + 1.74) (the identified model; its dead
# time L is the scenario's latency, through the loop's delay line). A scenario or rig that wants what a real VISCA
# camera does (absolute moves at a set speed, one round trip late) replaces it with
#   actuator_override: {axes: [pan, tilt], model: visca, speed_deg_s: 50}
# Zoom: the normalised zoom z (0 wide, 1 full optical tele), moved by a drive that goes wide to tele in 3 s (the
# D70's optical zoom takes a few seconds end to end; ours). The dc_velocity model counts its speed in "degrees" of
# the joint's own unit: 19.1 deg/s is 0.333 a second. The lens: 48 deg horizontal at the wide end, 18x optical
# (the D70's), magnification 18^z.
name: ptz_stereo
mjcf: ptz_stereo.xml
urdf: ptz_stereo.urdf
joints:
  left_pan: {part: camera, camera: left, axis: pan, commands: [position, position_speed], actuator: {model: identified}}
  left_tilt: {part: camera, camera: left, axis: tilt, commands: [position, position_speed], actuator: {model: identified}}
  left_zoom:
    {part: camera, camera: left, axis: zoom, commands: [position, position_speed],
     actuator: {model: dc_velocity, max_velocity_deg_s: 19.1, max_accel_deg_s2: 200, control_period: 0.01,
                position_gain: 40}}
  right_pan: {part: camera, camera: right, axis: pan, commands: [position, position_speed], actuator: {model: identified}}
  right_tilt: {part: camera, camera: right, axis: tilt, commands: [position, position_speed], actuator: {model: identified}}
  right_zoom:
    {part: camera, camera: right, axis: zoom, commands: [position, position_speed],
     actuator: {model: dc_velocity, max_velocity_deg_s: 19.1, max_accel_deg_s2: 200, control_period: 0.01,
                position_gain: 40}}
cameras:
  left: {dominant: true, width: 640, height: 480, fps: 25, zoom: {hfov_wide_deg: 48, ratio: 18}}
  right: {width: 640, height: 480, fps: 25, zoom: {hfov_wide_deg: 48, ratio: 18}}
rest: {}
