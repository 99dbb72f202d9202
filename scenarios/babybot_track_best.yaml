# Babybot with everything on, the best preset, from a learned state (models/heads/babybot/learned.json: C, both
# eyes' saccade maps and the neck's, as scripts/learn_babybot.sh learns them through the paper's phases in
# babybot_development_best): a red toy wandering in 3-D (a random walk across, 0.6-1.0 m in depth), followed by both
# eyes' closed loops and saccades, the neck following the eyes (eqs. 11 and 14) and the VOR counter-rotating the eyes
# as the neck turns. The paper preset's run: babybot_track.
name: babybot_track_best
head: babybot
duration: 30.0
latency: 0.02
stimulus: {type: toy, motion: wander, field_deg: 20, speed_deg_s: 10, distance: 0.8, depth_range: 0.2, approach_time: 1.0}
tracker: {type: colour, preset: best, eyes: both, lost_frames: 0}
controller_start: 1.0
controller: {type: sensorimotor, preset: best, learn_jacobian: false, learn_saccades: false, neck: true, vor: true,
             neck_predicted: true, neck_map: true, learn_neck_map: false,
             load: models/heads/babybot/learned.json}
# Not expected here: the issue's gaze within 2 deg on 90% of frames (99% by left_gaze_err_deg, which
# test_babybot.cpp checks) has no figure in metrics.json.
expect:
  - that: -7.7 <= gaze.visual_error_px.final <= 7.7
    why: "the left eye ends on the toy: its mean horizontal offset over the last 3 s within the issue's 2 deg
      (7.7 px at f = 221.7 px)"
  - that: gaze.neck_deviation_deg.max_abs >= 3
    why: "the neck follows the eyes (eqs. 11 and 14) by several degrees (test_babybot.cpp: over 3 deg)"
