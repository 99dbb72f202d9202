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
