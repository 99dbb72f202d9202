# The Babybot head on a real Dynamixel bus: five X-series servos (XM430 and kin) in velocity mode, IDs 1-5, on a
# U2D2 (or any half-duplex TTL/RS-485 adapter) at /dev/ttyUSB0, 1 Mbaud. The servos stand in for the paper's DC
# motors behind harmonic drives: velocity commands, encoders read back.
#   gazelab hw probe --rig rigs/babybot_dynamixel.yaml
# Set each servo's Baud Rate (address 8) to 3 (1 Mbaud) and its ID beforehand (the factory default is ID 1 at
# 57600 baud). Opening the bus switches every mapped servo to velocity mode (Operating Mode 1) with Goal Velocity 0
# and turns its torque on; stop and exit send Goal Velocity 0 (velocity mode has no position hold).
head: babybot
actuators:
  type: dynamixel
  port: /dev/ttyUSB0
  baud: 1000000            # 9600, 57600 (the servos' default), 115200, 1000000, 2000000, 3000000, 4000000, 4500000
  update_period: 0.01      # one Sync Write of Goal Velocity + one Sync Read (5 x 8 bytes) a round: ~2 ms at 1 Mbaud
  # Per joint: the servo's id, direction (1 or -1: flip a joint whose encoder counts against the head's convention),
  # offset (Present Position, in ticks, at 0 deg: measure it with the head in its zero pose), and per_degree
  # (ticks per joint degree: 4096/360 = 11.3778 when the servo turns the joint directly; times a gear ratio).
  joints:
    neck_pan: {id: 1, direction: 1, offset: 2048, per_degree: 11.3777778}
    neck_tilt: {id: 2, direction: 1, offset: 2048, per_degree: 11.3777778}
    eye_tilt: {id: 3, direction: 1, offset: 2048, per_degree: 11.3777778}
    right_eye_pan: {id: 4, direction: 1, offset: 2048, per_degree: 11.3777778}
    left_eye_pan: {id: 5, direction: 1, offset: 2048, per_degree: 11.3777778}
cameras:
  type: v4l2
  devices: [/dev/video0, /dev/video1]
