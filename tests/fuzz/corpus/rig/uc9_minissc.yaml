# The real 9-DoF head: hobby servos on two chained Mini SSC II boards at 9600 baud, two USB cameras.
#   gazelab hw probe --rig rigs/uc9_minissc.yaml
head: uc9
actuators:
  type: minissc
  port: /dev/ttyUSB0
  baud: 9600
  update_period: 0.0225   # 9 servos x 2.5 ms
  # Per joint: servo number (0-7 on the first board, 8-15 on the second), the tick at 0 deg, direction, and
  # ticks per degree (Table 1's resolutions); add table: [[deg, tick], ...] for a measured linkage curve.
  joints:
    neck_pan: {channel: 0, neutral: 127, direction: 1, per_degree: 1.4085}
    neck_tilt: {channel: 1, neutral: 127, direction: 1, per_degree: 5.8824}
    left_eye_pan: {channel: 2, neutral: 127, direction: 1, per_degree: 2.7027}
    left_eye_tilt: {channel: 3, neutral: 127, direction: 1, per_degree: 3.5714}
    right_eye_pan: {channel: 4, neutral: 127, direction: 1, per_degree: 3.0303}
    right_eye_tilt: {channel: 5, neutral: 127, direction: 1, per_degree: 3.7037}
    jaw: {channel: 6, neutral: 102, direction: 1, per_degree: 2.0000}
    eyebrow: {channel: 7, neutral: 117, direction: 1, per_degree: 2.0000}
    smile: {channel: 8, neutral: 127, direction: 1, per_degree: 2.0000}
cameras:
  type: v4l2
  devices: [/dev/video0, /dev/video1]
