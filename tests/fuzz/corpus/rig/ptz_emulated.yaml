# Hardware in the loop, emulated: the PTZ stereo rig's two EVI-D70 cameras daisy-chained on one VISCA line over a
# pseudo-terminal, to an emulated chain that decodes every packet and answers as the cameras do: ACK at once and
# Completion when the move has finished, two command sockets per camera (a third command is refused, 60 03), the
# error replies, and each reply no sooner than the 9600-baud line would bring it. Its decoded absolute moves (target
# and speed) drive the simulated cameras, and the simulated positions come back in every position inquiry. The same
# calibration as rigs/ptz_visca.yaml, so every command and every reading crosses real VISCA framing.
# The simulated pan and tilt must then be VISCA cameras (absolute moves at a speed), not the head's default, the
# paper's identified plant (whose input is no position): put this in the scenario
#   actuator_override: {axes: [pan, tilt], model: visca}
#   gazelab run SCENARIO --rig rigs/ptz_emulated.yaml
head: ptz_stereo
actuators:
  type: visca
  port: emulated
  baud: 9600               # the emulator spends 10/9600 s a byte on the line, both ways
  update_period: 0.04      # a frame at 25 Hz: an absolute move and its ACK are 18.7 ms a camera, 37.4 ms for both
  # Per joint: the camera's address on the chain (Address Set numbers them from the controller: 1 left, 2 right), its
  # axis (pan, tilt or zoom), and for pan and tilt direction, offset (the camera's counts at 0 deg) and per_degree
  # (counts per joint degree: 13.33 on a D70, 0.075 deg a count). A D70's pan counts grow to the right and the head's
  # pan turns the view left: direction -1 (check it on the rig with gazelab hw jog). A zoom takes no calibration:
  # 0 wide, 1 full optical tele (zoom position 4000h), linear in between.
  joints:
    left_pan: {camera: 1, axis: pan, direction: -1, offset: 0, per_degree: 13.3333333}
    left_tilt: {camera: 1, axis: tilt, direction: 1, offset: 0, per_degree: 13.3333333}
    left_zoom: {camera: 1, axis: zoom}
    right_pan: {camera: 2, axis: pan, direction: -1, offset: 0, per_degree: 13.3333333}
    right_tilt: {camera: 2, axis: tilt, direction: 1, offset: 0, per_degree: 13.3333333}
    right_zoom: {camera: 2, axis: zoom}
cameras: sim
