# Step response (Fig. 6 left of Kim, Lau & Triesch). The ball slides into place near the image edge, 75 px right
# of centre at 160 px width, while the head holds still and the tracker bootstraps its cues on the motion; the
# loop is switched on at controller_start (t = 1 s here, "t = 0" of the figure): the eye moves first, the neck
# after it.
head: uc9
stimulus:
  type: step
  distance: 0.56          # a 67 mm ball spans about 10 px at 160x120
  offset_px: [75, 0]
  approach_px: [-25, 0]   # it arrives from 25 px further in ...
  approach_time: 0.6      # ... over 0.6 s, then rests
cameras: {width: 160, height: 120, fps: 30}
physics: {timestep: 0.001}
latency: 0.02             # s of processing between a frame and its command
duration: 6
controller_start: 1.0
seed: 1
tracker: {type: democratic, target: ball}
controller:
  type: partitioned
  predictor: true
  binocular: vergence
  # Table 2, except vergence: its K_P = 0.075 (right-eye ticks per full-resolution pixel of disparity per frame)
  # closes a 7 deg vergence error by 15% a frame; twice that converges within 10 frames without overshoot.
  gains: {vergence: [0.15, 0.1]}
rig: rigs/sim.yaml
record: {video: true, frames: true}
