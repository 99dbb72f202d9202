# Servo characterisation: eye and neck steps of 5 to 40 degrees (as Fig. 2 of Kim, Lau & Triesch), one joint at a
# time, each held long enough to settle. No target: the script ignores the images.
head: uc9
stimulus: {type: none}
cameras: {width: 160, height: 120, fps: 250}   # 4 ms log rows: saccades last tens of ms
physics: {timestep: 0.001}
duration: 12
seed: 1
tracker: {type: truth}
controller:
  type: script
  steps:
    # left eye pan: 5, 10, 20, 40 deg steps (-20 -> +20 is the 40 deg one)
    - {joint: left_eye_pan, t: 0.5, deg: 5}
    - {joint: left_eye_pan, t: 1.0, deg: -5}
    - {joint: left_eye_pan, t: 1.5, deg: 5}
    - {joint: left_eye_pan, t: 2.0, deg: -15}
    - {joint: left_eye_pan, t: 2.5, deg: 5}
    - {joint: left_eye_pan, t: 3.0, deg: -20}
    - {joint: left_eye_pan, t: 3.5, deg: 20}
    - {joint: left_eye_pan, t: 4.0, deg: 0}
    # left eye tilt: 5, 10, 20 deg
    - {joint: left_eye_tilt, t: 4.5, deg: 5}
    - {joint: left_eye_tilt, t: 5.0, deg: -5}
    - {joint: left_eye_tilt, t: 5.5, deg: 15}
    - {joint: left_eye_tilt, t: 6.0, deg: 0}
    # neck pan: 5, 10, 20, 40 deg
    - {joint: neck_pan, t: 6.5, deg: 5}
    - {joint: neck_pan, t: 7.0, deg: -5}
    - {joint: neck_pan, t: 7.5, deg: 15}
    - {joint: neck_pan, t: 8.0, deg: -5}
    - {joint: neck_pan, t: 8.5, deg: 35}
    - {joint: neck_pan, t: 9.5, deg: 0}
    # neck tilt: 5, 10, 20 deg
    - {joint: neck_tilt, t: 10.0, deg: 5}
    - {joint: neck_tilt, t: 10.5, deg: -5}
    - {joint: neck_tilt, t: 11.0, deg: 15}
    - {joint: neck_tilt, t: 11.5, deg: 0}
rig: rigs/sim.yaml
# At least, not exactly, 12: the detector finds some steps as two saccades (a dip in speed mid-step).
expect:
  - that: saccades.count >= 12
    why: "each of the 12 scripted eye steps (5 to 40 deg) is a saccade: faster than 30 deg/s and accelerating beyond
      8000 deg/s^2 (EyeLink's thresholds); the neck's 10 steps accelerate less and count as head movements"
