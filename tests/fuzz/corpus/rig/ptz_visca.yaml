# The real PTZ stereo rig: two Sony EVI-D70 cameras on a fixed bar, daisy-chained on one VISCA RS-232 line (the
# controller's port to the left camera's VISCA IN, its VISCA OUT to the right camera's IN, cross cables) on a USB
# serial adapter at /dev/ttyUSB0, 9600 baud 8N1 (the D70's rate); their video through V4L2 capture devices.
#   gazelab hw probe --rig rigs/ptz_visca.yaml
# Opening the line sends Address Set (the left camera becomes 1, the right 2; fewer cameras than mapped is refused),
# IF_Clear to each, and reads where each stands. Each camera holds two commands at once: the backend waits for a
# socket, and sends only the newest target. Budget at 9600 baud: an absolute move and its ACK 18.7 ms, a pan-tilt
# inquiry 16.7 ms, a zoom inquiry 12.5 ms: about 48 ms a camera for a full command-and-read cycle, more than a 40 ms
# frame, so a cycle of both cameras takes about 96 ms.
head: ptz_stereo
actuators:
  type: visca
  port: /dev/ttyUSB0
  baud: 9600               # the only rate the D70's RS-232 runs at
  update_period: 0.04      # a command round a frame (25 Hz); the reads come on top (see the budget above)
  # Per joint: the camera's address (1 left, 2 right), its axis (pan, tilt or zoom), and for pan and tilt direction
  # (1 or -1: a D70's pan counts grow to the right, the head's pan turns the view left; confirm with gazelab hw jog),
  # offset (the camera's counts with the joint at 0 deg: the D70's home is 0) and per_degree (counts per joint
  # degree: 13.33, 0.075 deg a count). A zoom takes no calibration: 0 wide, 1 full optical tele (4000h), linear.
  joints:
    left_pan: {camera: 1, axis: pan, direction: -1, offset: 0, per_degree: 13.3333333}
    left_tilt: {camera: 1, axis: tilt, direction: 1, offset: 0, per_degree: 13.3333333}
    left_zoom: {camera: 1, axis: zoom}
    right_pan: {camera: 2, axis: pan, direction: -1, offset: 0, per_degree: 13.3333333}
    right_tilt: {camera: 2, axis: tilt, direction: 1, offset: 0, per_degree: 13.3333333}
    right_zoom: {camera: 2, axis: zoom}
# The D70's analog video (S-Video or composite) through two capture devices, in the head's camera order: left, right.
cameras:
  type: v4l2
  devices: [/dev/video0, /dev/video1]
