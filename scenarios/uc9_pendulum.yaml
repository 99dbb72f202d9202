# Oscillatory input (Fig. 6 right of Kim, Lau & Triesch), the paper preset: the paper as written, as uc9_step.yaml
# says (eq. 7 without the neck's efference copy, Table 2's gains for all five loops, the shape template blended in
# by eq. 5, eq. 2's argmax as the estimate). The tennis-ball pendulum swings +-40 px across the left eye's
# 160x120 view; the tracker bootstraps its cues on the motion and the head tracks it from t = 0.5 s, the eye at
# once and the neck slowly after it ("the visual error follows the oscillation of the swinging ball with the same
# frequency"). uc9_pendulum_best.yaml takes the best preset's departures.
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
tracker: {type: democratic, target: ball, estimate: argmax, shape_start: blend}   # see uc9_step.yaml
controller:
  type: partitioned
  predictor: true
  neck_compensation: false
  binocular: vergence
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
  # Pursuit, bounded from the step response rather than from this run: the same eye and neck loops, with the
  # neck's pull on the eye taken out by its efference copy, settle a step within 1.5 s (uc9_step.yaml with the copy
  # on: 1.27 s in metrics.json's 2% band; Uc9Step.TheEfferenceCopyRemovesTheOvershoot). As a first-order loop that
  # is a time constant of at most 1.5 / 4 = 0.375 s, which at this swing's 0.5 Hz (w tau <= 1.18) follows with
  # gain >= 1 / sqrt(1 + 1.18^2) = 0.65 and lags by at most atan(1.18) = 50 deg, plus 10 deg for the loop's dead
  # time (20 ms latency and a 33 ms frame), leaving a retinal error of at most 1.18 / sqrt(1 + 1.18^2) = 0.76 of the
  # swing's 18 deg RMS, 13.7 deg. Without the copy (the paper's eq. 7, here) the neck's turn is not taken back out
  # of the eye's command: it carries the eye along toward the ball, so the gaze follows at least as closely (gain
  # 0.92 and 42 deg of lag here; 0.71 and 43 deg with --set controller.neck_compensation=true). uc9_step's own
  # 2.9 s is its overshoot's, not pursuit's.
  - that: oscillation.gain >= 0.64
    why: "pursuit: the gaze follows at least 0.65 of the swing (see above); an eye loop at a quarter of Table 2's
      gain follows at 0.34, 74 deg behind, 17.8 deg RMS (test_pursuit.py)"
  - that: oscillation.phase_deg >= -60
    why: "pursuit: the gaze lags the ball by at most 50 deg plus 10 deg of dead time (see above)"
  - that: oscillation.rms_retinal_error < 14
    why: "pursuit: the retinal error left is at most 0.76 of a still head's 18 deg RMS, 13.7 deg (see above)"
