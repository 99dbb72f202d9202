# A step target for the pan-tilt camera: a ball appears 60 px right of and 40 px below the image centre (of the
# 320x240 image) at 0.8 m; the truth tracker reports it and the centring controller turns the camera onto it.
head: pantilt
stimulus: {type: step, distance: 0.8, offset_px: [60, 40]}
cameras: {width: 320, height: 240, fps: 30}
physics: {timestep: 0.001}
latency: 0.0
duration: 2
controller_start: 0.2
seed: 1
tracker: {type: truth}
controller: {type: centring, gain: 6.0}
rig: rigs/sim.yaml
record: {video: true}
expect:
  - that: step_response.visual_error_px.y_initial between 59 and 61
    why: "the ball appears 60 px right of the centre (offset_px) and the camera holds still until controller_start"
  - that: step_response.visual_error_px.y_final between -3 and 3
    why: "the camera centres it: within 3 px at the end (test_pantilt.cpp; the tilt servo's 0.4 deg tick is 1.8 px)"
  - that: step_response.eye_deviation_deg.y_final <= -10
    why: "by turning right (negative pan) by about atan(60 / 257.3 px) = 13 deg (test_pantilt.cpp: beyond -10 deg)"
