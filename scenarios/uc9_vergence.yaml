# Vergence (Sec. 4.2, Fig. 5 of Kim, Lau & Triesch): a ball 0.4 m in front of the left eye, which already fixates it
# when the loop is switched on; the right eye starts parallel, 9 deg off the ball, and the Gabor-jet disparity
# steers it onto the left eye's target. The paper preset (see uc9_step.yaml): Table 2's K_P = 0.075 (right-eye ticks
# per full-resolution pixel of disparity per frame) converges in "several frames"; twice it, within 10
# (test_uc9_tracking.cpp).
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
# eq. 2's estimate as in uc9_step.yaml: the bare argmax, which lands on the edge of the cues' plateaus (here 5.1 px
# off the ball's centre on average, the best preset's centroid 3.4 px; metrics.json's tracking).
tracker: {type: democratic, target: ball, estimate: argmax, shape_start: blend}
controller:
  type: partitioned
  neck_compensation: false
  binocular: vergence
rig: rigs/sim.yaml
record: {video: true}
# Not expected here: the scenario's point, the right eye converging on the ball within 30 frames (10 at twice the
# gain; test_uc9_tracking.cpp checks right_gaze_err_deg), has no figure in metrics.json.
expect:
  - that: -1.5 <= step_response.visual_error_px.y_initial <= 1.5
    why: "the left eye already fixates the ball at switch-on: within 1 deg (1.5 px at f = 83.9 px;
      test_uc9_tracking.cpp)"
  - that: -4 <= step_response.visual_error_px.y_final <= 4
    why: "and keeps it within 4 px, well inside its 7 px radius: DI's estimate drifts about 3 px off the ball's
      centre as the colour model, adapted from the ColorChecker prior by the paper's 3x3 patch rule, settles on the
      part of the ball nearest the prior's colour, and the eye centres the estimate (y_final -2.3 px with the
      argmax, -2.0 with the centroid; 0 with the renderer's ball colour as the prior)"
  - that: gaze.eye_deviation_deg.max_abs <= 2
    why: "the left eye, on the ball already, stays on it while the right eye converges: it moves only to centre the
      argmax, which rests on the edge of the colour plateau about 2 px off where it was at switch-on (1.4 deg; the
      centroid 0.7 deg); the right eye's offset is 9 deg"
