# Step response (Fig. 6 left of Kim, Lau & Triesch), the paper preset: the paper as written. The ball slides into
# place near the image edge, 75 px right of centre at 160 px width, while the head holds still and the tracker
# bootstraps its cues on the motion; the loop is switched on at controller_start (t = 1 s here, "t = 0" of the
# figure): the eye moves first, the neck after it, the eye turns back against the neck near the end of the move and
# the visual error overshoots there. The paper's choices: the shape template blended in by eq. 5 from an arbitrary
# start (tracker.shape_start), eq. 7 without the neck's efference copy (controller.neck_compensation), Table 2's
# gains for all five loops (vergence 0.075 included: the defaults), eq. 2's argmax as the estimate (below).
# uc9_step_best.yaml takes the best preset's departures. The field of view: the paper's 100 deg diagonal (4 mm lens)
# gives a focal length of 83.9 px at 160x120, where its "+-80 px (+-35 deg)" would mean 114 px; the head keeps the
# lens it names.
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
# eq. 2's bare argmax (estimate: argmax) holds the ball here 3.7 px off its centre once it rests (10 px ball), where
# the centroid of the result map's top (estimate: centroid, the best preset's departure) holds it 1.7 px off
# (Uc9Step.WithTheBareArgmaxTheRestingBallIsHeldAtItsEdge): colour and shape give plateaus as wide as the ball, and
# the argmax lands on a plateau's edge. So the loop comes to rest with the ball 3.1 px right of the image centre
# (2.4 deg), and the overshoot is measured past that rest (metrics.json's overshoot_pct: 7.9 px of the 72 px step).
tracker: {type: democratic, target: ball, estimate: argmax, shape_start: blend}
controller:
  type: partitioned
  predictor: true
  neck_compensation: false
  binocular: vergence
rig: rigs/sim.yaml
record: {video: true}  # frames (PNG, for gazelab replay) on request: --set record.frames=true
expect:
  - that: step_response.visual_error_px.overshoot_pct > 7
    why: "the paper: \"There is an overshoot in the visual error at the end of the movement\": past the 5 px (7% of
      the 72 px from the step to where the error rests) the paper tuned its eye gains to with the neck off, as the
      neck's own motion carries the eye past the ball (7.9 px, 10.9%; test_uc9_tracking.cpp; the efference copy of
      uc9_step_best removes it)"
  - that: step_response.visual_error_px.settling_time <= 4
    why: "and settles into the 2% band (1.5 px, 1 deg) about where it rests within 4 s of switch-on (2.9 s)"
  - that: gaze.eye_deviation_deg.peak <= -10
    why: "the eye moves first and far toward the ball on the right (negative pan): over 10 deg (test_uc9_tracking.cpp)"
  - that: step_response.eye_deviation_deg.y_final between -2 and 2
    why: "then comes back near the centre as the neck takes over: within 20% of that 10 deg (test_uc9_tracking.cpp)"
  - that: step_response.neck_deviation_deg.y_final <= -30
    why: "the neck carries at least 80% (test_uc9_tracking.cpp) of the gaze shift onto the ball 75 px right
      (atan(75 / 83.9 px) = 42 deg from the eye, about 38 deg about the neck's axis)"
