# Hardware in the loop, emulated: the 9-DoF head on a Pololu Maestro (compact protocol) over a pseudo-terminal, to
# an emulator that decodes the bytes as the board does (Set Target in quarter-microseconds, the Serial protocol
# error bit for malformed input) and answers Get Position and Get Errors. Its decoded targets drive the simulated
# head's servos. The same calibration as rigs/uc9_maestro.yaml.
#   gazelab run scenarios/uc9_pendulum.yaml --rig rigs/uc9_maestro_emulated.yaml
head: uc9
actuators:
  type: maestro
  port: emulated
  baud: 115200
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
cameras: sim
