# Hardware in the loop, emulated: the Babybot head's five joints on a Dynamixel Protocol 2.0 bus over a
# pseudo-terminal, to an emulated bus of X-series servos (IDs 1-5) that decodes every packet (CRC, byte stuffing)
# and answers with real status packets. Its decoded Goal Velocities drive the simulated head's velocity drives, and
# the simulated encoders come back as Present Position / Present Velocity in every Sync Read. The same calibration
# as rigs/babybot_dynamixel.yaml, so every command and every reading crosses real serial framing.
#   gazelab run SCENARIO --rig rigs/babybot_emulated.yaml
head: babybot
actuators:
  type: dynamixel
  port: emulated
  baud: 1000000            # a pty ignores it; the backend sizes its reply timeout by it
  update_period: 0.01
  # Per joint: servo id, direction, offset (ticks at 0 deg), per_degree (ticks per joint degree).
  joints:
    neck_pan: {id: 1, direction: 1, offset: 2048, per_degree: 11.3777778}
    neck_tilt: {id: 2, direction: 1, offset: 2048, per_degree: 11.3777778}
    eye_tilt: {id: 3, direction: 1, offset: 2048, per_degree: 11.3777778}
    right_eye_pan: {id: 4, direction: 1, offset: 2048, per_degree: 11.3777778}
    left_eye_pan: {id: 5, direction: 1, offset: 2048, per_degree: 11.3777778}
cameras: sim
