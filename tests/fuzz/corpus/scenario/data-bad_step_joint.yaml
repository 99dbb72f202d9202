head: uc9
duration: 1
controller:
  type: script
  steps:
    - {joint: left_eye_pan, t: 0.5, deg: 5}
    - {joint: tail_wag, t: 1.0, deg: 5}
