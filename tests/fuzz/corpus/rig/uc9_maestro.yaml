# The 9-DoF head on a Pololu Maestro (USB: the command port is /dev/ttyACM0; its baud setting is ignored).
head: uc9
actuators:
  type: maestro
  port: /dev/ttyACM0
  baud: 115200
  # device: 12            # uncomment for the Pololu protocol (AA device ...) on a shared line
  update_period: 0.01
  # Per joint: channel, pulse width at 0 deg (us), direction, us per degree; table: [[deg, us], ...] optional.
  joints:
    neck_pan: {channel: 0, neutral: 1500, direction: 1, per_degree: 10.0}
    neck_tilt: {channel: 1, neutral: 1500, direction: 1, per_degree: 10.0}
    left_eye_pan: {channel: 2, neutral: 1500, direction: 1, per_degree: 10.0}
    left_eye_tilt: {channel: 3, neutral: 1500, direction: 1, per_degree: 10.0}
    right_eye_pan: {channel: 4, neutral: 1500, direction: 1, per_degree: 10.0}
    right_eye_tilt: {channel: 5, neutral: 1500, direction: 1, per_degree: 10.0}
    jaw: {channel: 6, neutral: 1500, direction: 1, per_degree: 10.0}
    eyebrow: {channel: 7, neutral: 1500, direction: 1, per_degree: 10.0}
    smile: {channel: 8, neutral: 1500, direction: 1, per_degree: 10.0}
cameras:
  type: v4l2
  devices: [/dev/video0, /dev/video1]
