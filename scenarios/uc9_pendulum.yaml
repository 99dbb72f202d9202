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
  gains: {vergence: [0.15, 0.1]}   # twice Table 2's K_P: see uc9_vergence.yaml
rig: rigs/sim.yaml
record: {video: true}  # frames (PNG, for gazelab replay) on request: --set record.frames=true
expect:
  - that: tracking.frames == 300
    why: "the head never turns the ball out of the left eye's view: in view on all 300 frames (10 s at 30 Hz;
      test_uc9_tracking.cpp)"
  - that: tracking.precision_5px >= 0.95
    why: "DI holds the ball: on 95% of frames (test_uc9_tracking.cpp) within 5 px, the radius of the 10 px ball"
  - that: oscillation.rms_retinal_error < 18
    why: "the eye moves to reduce the visual error (the paper): below a still head's, the swing's RMS
      (25.5 deg / sqrt(2) = 18 deg)"
  # Pursuit, bounded from the step response rather than from this run: the same loop and gains settle a step
  # within 1.5 s (uc9_step.yaml with its efference copy on: Uc9Step.TheEfferenceCopyRemovesTheOvershoot). As a
  # first-order loop that is a time constant of at most 1.5 / 4 = 0.375 s, which at this swing's 0.5 Hz
  # (w tau <= 1.18) follows with gain >= 1 / sqrt(1 + 1.18^2) = 0.65 and lags by at most atan(1.18) = 50 deg, plus 10 deg for the loop's dead time (20 ms latency and a 33 ms frame), leaving a retinal
  # error of at most 1.18 / sqrt(1 + 1.18^2) = 0.76 of the swing's 18 deg RMS, 13.7 deg.
  - that: oscillation.gain >= 0.64
    why: "pursuit: the gaze follows at least 0.65 of the swing (see above); an eye loop at a quarter of Table 2's
      gain follows a quarter of it, 0.25 (test_pursuit.py)"
  - that: oscillation.phase_deg >= -60
    why: "pursuit: the gaze lags the ball by at most 50 deg plus 10 deg of dead time (see above)"
  - that: oscillation.rms_retinal_error < 14
    why: "pursuit: the retinal error left is at most 0.76 of a still head's 18 deg RMS, 13.7 deg (see above)"
