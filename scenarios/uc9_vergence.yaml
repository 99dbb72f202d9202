# Vergence (Sec. 4.2, Fig. 5 of Kim, Lau & Triesch): a ball 0.4 m in front of the left eye, which already fixates it
# when the loop is switched on; the right eye starts parallel, 9 deg off the ball, and the Gabor-jet disparity
# steers it onto the left eye's target.
head: uc9
stimulus:
  type: step
  distance: 0.4
  offset_px: [0, 0]
  approach_px: [-20, 0]   # slides in over 0.6 s so the tracker can bootstrap on its motion
  approach_time: 0.6
cameras: {width: 160, height: 120, fps: 30}
physics: {timestep: 0.001}
latency: 0.02
duration: 2.5
controller_start: 1.0
seed: 1
tracker: {type: democratic, target: ball}
controller:
  type: partitioned
  binocular: vergence
  gains: {vergence: [0.15, 0.1]}   # see uc9_step.yaml
rig: rigs/sim.yaml
record: {video: true}
