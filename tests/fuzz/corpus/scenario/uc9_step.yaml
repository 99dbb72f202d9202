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
record: {video: true}  # frames (PNG, for gazelab replay) on request: --set record.frames=true
expect:
  - that: step_response.visual_error_px.settling_time <= 1.5
    why: "the gaze settles within 1.5 s of switch-on (test_uc9_tracking.cpp); the 2% band here (1.5 px, 1 deg) is
      the tighter test"
  - that: step_response.visual_error_px.peak >= -5
    why: "at most 5 px past the centre, the bound the paper tuned its eye gains to with the neck off; here the neck's
      efference copy (neck_compensation, a departure from eq. 7) keeps it; the paper's own controller overshoots"
  - that: step_response.eye_deviation_deg.peak <= -10
    why: "the eye moves first and far toward the ball on the right (negative pan): over 10 deg (test_uc9_tracking.cpp)"
  - that: step_response.eye_deviation_deg.y_final between -2 and 2
    why: "then comes back near the centre as the neck takes over: within 20% of that 10 deg (test_uc9_tracking.cpp)"
  - that: step_response.neck_deviation_deg.y_final <= -30
    why: "the neck carries at least 80% (test_uc9_tracking.cpp) of the gaze shift onto the ball 75 px right
      (atan(75 / 83.9 px) = 42 deg from the eye, about 38 deg about the neck's axis)"
