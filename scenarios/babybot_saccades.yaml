# Babybot, Fig. 7a against 7b and the Fig. 9 map, learned from nothing by both eyes: a red toy held still for 14 s (the
# first learning stage: C from 0, eq. 9, while exploration decays), then jumping to a random place within 15 deg every
# 1.5 s. Each jump above the threshold starts a trial per eye; each foveation trains that eye's saccade map (eq. 10),
# which fires once it holds 40 pairs. learned.json in the run folder keeps C and the maps (load it with
# controller.load). The paper preset; babybot_saccades_best gives the named departures (local linear map units,
# ballistic saccades aimed again at every frame of their flight, training pairs that include the error left).
# This preset, as shipped: each eye's median landing error (the gaze 3 frames after a jump) 4-5 deg over its first 100
# trials, 2.5-3 deg over its last 100; after the paper's hour (--set duration=3600) 2.1 deg (8 px), below 5 px from
# the 6th frame (README).
name: babybot_saccades
head: babybot
duration: 340.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 15, interval: 1.5, approach_time: 1.0, first_hold: 14, distance: 0.8}
# lost_frames 0: the toy keeps its colour, so the tracker keeps its model when a jump takes it out of sight.
tracker: {type: colour, eyes: both, lost_frames: 0}
controller_start: 1.0
controller: {type: sensorimotor, preset: paper}
record: {video: false}
expect:
  - that: learning.jacobian_error_at_steps.10 < 0.3
    why: "the first learning stage: C from 0 is stable after about ten steps (Fig. 8; the issue's bound: 0.3)"
  - that: learning.jacobian_error_at_steps.200 < 0.1
    why: "and precise after about 200 (Fig. 8; the issue's bound: 0.1)"
  - that: saccades_learned.eyes.left.trend.ratio < 0.8
    why: "the left eye's saccades land closer as its map learns: the last 100 trials' median landing error clearly
      below the first 100's (the issue; tests/sweep/test_babybot_learning.py: not without learning)"
  - that: saccades_learned.eyes.right.trend.ratio < 0.8
    why: "the same for the right eye, with its own C and map"
  - that: saccades_learned.before.landing_error_deg.median > 3
    why: "Fig. 7a: the closed loop alone foveates slowly. At the paper's gain of 4/s three frames (0.12 s) cut a
      jump above the 20 px (5.2 deg) threshold by about 38%, leaving over 3 deg"
