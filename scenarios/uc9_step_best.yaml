# uc9_step (Fig. 6 left of Kim, Lau & Triesch) with the best preset's departures from the paper, each a named
# option (uc9_pendulum_best.yaml says what each does): the tracker's whole-template shape start
# (tracker.shape_start), the centroid of the result map's top as eq. 2's estimate (tracker.estimate), its sub-pixel
# read-out (tracker.subpixel),
# predictive pursuit (controller.predictive) and the neck's efference copy (controller.neck_compensation). The eye
# goes to where the filter puts the ball at once instead of closing eq. 6's PD on the error. The gaze settles in
# 2.0 s, against 2.9 s for uc9_step (the paper preset) but 1.27 s with the efference copy alone: once on the ball,
# the eye's last ticks decide it (see the expect below; README).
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
tracker: {type: democratic, target: ball, estimate: centroid, shape_start: whole, subpixel: true}
controller:
  type: partitioned
  predictive: true       # see uc9_pendulum_best.yaml
  lead_s: 0.06
  pursuit_accel: 10
  pursuit_noise_px: 0.2
  neck_compensation: true
  binocular: vergence
  # Table 2, except vergence: its K_P = 0.075 (right-eye ticks per full-resolution pixel of disparity per frame)
  # closes a 7 deg vergence error by 15% a frame; twice that converges within 10 frames without overshoot.
  gains: {vergence: [0.15, 0.1]}
rig: rigs/sim.yaml
record: {video: true}  # frames (PNG, for gazelab replay) on request: --set record.frames=true
expect:
  - that: tracking.mean <= 1.0
    why: "the sub-pixel read-out: a mean centre error of at most 1 px (issue 11)"
  - that: tracking.precision_2px >= 0.9
    why: "the sub-pixel read-out: within 2 px of the ball's centre on 90% of frames (issue 11)"
  - that: step_response.visual_error_px.settling_time <= 2.5
    why: "the gaze settles within 2.5 s of switch-on (2.0 s; uc9_step, the paper preset, 2.9 s): the band is 1.5 px
      about the final error, and the eye comes to rest a tick (0.55 px) either side of the ball, so the neck's last
      ticks decide it (0.52 s with the renderer's own colour as the prior, resting 0.6 px the other side)"
  - that: step_response.visual_error_px.peak >= -5
    why: "at most 5 px past the centre: the neck's efference copy keeps the eye from overshooting (uc9_step.yaml)"
  - that: step_response.neck_deviation_deg.y_final <= -30
    why: "the neck carries at least 80% of the gaze shift onto the ball, as in uc9_step.yaml"
