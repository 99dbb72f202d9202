# Oscillatory input (Fig. 6 right of Kim, Lau & Triesch): the tennis-ball pendulum swings +-40 px across the left
# eye's 160x120 view; the tracker bootstraps its cues on the motion and the head tracks it from t = 0.5 s, the eye
# at once and the neck slowly after it.
head: uc9
stimulus:
  type: pendulum
  length: 1.0        # m: period 2.006 s
  distance: 0.56     # m: the 67 mm ball spans about 10 px
  amplitude_px: 40
cameras: {width: 160, height: 120, fps: 30}
physics: {timestep: 0.001}
latency: 0.02
duration: 10
controller_start: 0.5
seed: 1
tracker: {type: democratic, target: ball}
controller:
  type: partitioned
  predictor: true
  binocular: vergence
  gains: {vergence: [0.15, 0.1]}   # see uc9_step.yaml
rig: rigs/sim.yaml
record: {video: true, frames: true}
expect:
  - that: tracking.frames == 300
    why: "the head never turns the ball out of the left eye's view: in view on all 300 frames (10 s at 30 Hz;
      test_uc9_tracking.cpp)"
  - that: tracking.precision_5px >= 0.95
    why: "DI holds the ball: on 95% of frames (test_uc9_tracking.cpp) within 5 px, the radius of the 10 px ball"
  - that: oscillation.rms_retinal_error < 18
    why: "the eye moves to reduce the visual error (the paper): below a still head's, the swing's RMS
      (25.5 deg / sqrt(2) = 18 deg)"
