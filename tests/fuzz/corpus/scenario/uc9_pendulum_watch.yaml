# The head holds still and watches the tennis-ball pendulum swing +-40 px across the left eye's 160x120 image.
# At 0.56 m a 67 mm ball spans about 10 px, as a 7x7 template expects.
head: uc9
stimulus:
  type: pendulum
  length: 1.0        # m: period 2*pi*sqrt(L/g) = 2.006 s
  distance: 0.56     # m along the left eye's optical axis
  amplitude_px: 40
cameras: {width: 160, height: 120, fps: 30}
physics: {timestep: 0.001}
latency: 0.0
duration: 10
seed: 1
tracker: {type: truth}
controller: none
rig: rigs/sim.yaml
expect:
  - that: tracking.frames == 300
    why: "the +-40 px swing stays inside the 160 px wide image on all 300 frames (10 s at 30 Hz;
      test_uc9_core_scenarios.cpp)"
  - that: saccades.count == 0
    why: "controller none: the head holds still (within one servo tick: test_uc9_core_scenarios.cpp)"
  - that: tracking.mean <= 0.001
    why: "the truth tracker without noise or delay reports the true centre (replay's truth baseline scores 0:
      test_replay.cpp)"
