# Babybot, Fig. 7a against 7b and the Fig. 9 map: a red toy held still for 14 s (the first learning stage: C from 0,
# eq. 9, while exploration decays), then jumping to a random place within 15 deg every 1.5 s. Each jump above the
# threshold starts a trial; each foveation trains the left eye's saccade map (eq. 10), which fires once it holds
# 40 pairs. learned.json in the run folder keeps C and the maps (load it with controller.load).
# The paper preset; `--set controller.preset=best` gives the named departures (local linear map units, ballistic
# saccades aimed again at every frame of their flight, a VOR that fades out on a stalled gyro).
name: babybot_saccades
head: babybot
duration: 300.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 15, interval: 1.5, approach_time: 1.0, first_hold: 14, distance: 0.8}
# lost_frames 0: the toy keeps its colour, so the tracker keeps its model when a jump takes it out of sight.
tracker: {type: colour, eyes: both, lost_frames: 0}
controller_start: 1.0
controller: {type: sensorimotor, preset: paper, exploration: {half_life: 50}}
record: {video: false}
# Not expected here: the learned saccades' landing (the issue, after Fig. 7b: median gaze error 3 frames after a jump
# at most 2 deg, 90% foveated within 3 steps; this preset: 4.5 deg, 15%); the best preset meets both (0.41 deg, 99%:
# each saccade aimed again at every frame of its flight; README). Nor the 200-step Jacobian (0.1; this preset: 0.259).
expect:
  - that: learning.jacobian_error_at_steps.10 < 0.3
    why: "the first learning stage: C from 0 is stable after about ten steps (Fig. 8; the issue's bound: 0.3)"
  - that: saccades_learned.before.trials >= 40
    why: "the map fires once it holds 40 pairs (see the top), and a trial gives it at most one pair"
  - that: saccades_learned.after.trials >= 1
    why: "the map fires within the run: its 40 pairs take about 40 of the 190 jumps of 286 s at one per 1.5 s"
  - that: saccades_learned.before.landing_error_deg.median > 3
    why: "Fig. 7a: the closed loop alone foveates slowly. At the paper's gain of 4/s three frames (0.12 s) cut a
      jump above the 20 px (5.2 deg) threshold by about 38%, leaving over 3 deg"
