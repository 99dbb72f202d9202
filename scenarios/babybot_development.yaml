# Babybot, the paper's sequence of learning phases (Sec. 5) from nothing: C = 0, empty saccade maps, no neck map.
#   1. the eyes' closed loop: the toy holds still for 14 s while exploration noise (eq. 9) drives the eyes and C is
#      fitted by recursive least squares, the neck still;
#   2. the saccade maps (eq. 10), one per eye, trained on each foveation once the toy starts jumping (every 1.5 s,
#      within 15 deg), firing once each holds 40 pairs;
#   3. the neck, once every eye's map holds 150 pairs: eqs. 11 and 14 driven by the eyes' predicted positions
#      (eq. 13), the VOR counter-rotating the eyes as it turns;
#   4. the neck's own inverse model (eq. 12), trained on each gaze shift and firing once it holds 20 pairs.
# The paper's hour: `--set duration=3600` (scripts/learn_babybot.sh runs it for learned.json); here 10 minutes.
# The report draws each phase's learning curve: C against the simulator's Jacobian (Fig. 8), each eye's landing
# error against its trials, and the neck's time to centre the eyes against its gaze shifts.
name: babybot_development
head: babybot
duration: 600.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 15, interval: 1.5, approach_time: 1.0, first_hold: 14, distance: 0.8}
tracker: {type: colour, eyes: both, lost_frames: 0}
controller_start: 1.0
controller: {type: sensorimotor, preset: paper, neck: true, vor: true,
             neck_after_map_samples: 150, neck_predicted: true, neck_map: true}
record: {video: false}
expect:
  - that: learning.jacobian_error_at_steps.10 < 0.3
    why: "phase 1, Fig. 8: C from 0 is stable after about ten steps (the issue's bound: 0.3)"
  - that: learning.jacobian_error_at_steps.200 < 0.1
    why: "phase 1, Fig. 8: precise after about 200 steps (the issue's bound: 0.1)"
  - that: learning.eyes.right.jacobian_error_at_steps.200 < 0.1
    why: "the right eye learns its own C as precisely"
  - that: saccades_learned.eyes.left.after.trials >= 100
    why: "phase 2: the left eye's map fires (40 pairs) and goes on learning"
  - that: saccades_learned.eyes.right.after.trials >= 100
    why: "and the right eye's"
  - that: neck_learned.phase_from_s <= 400
    why: "phase 3 begins once both eyes' maps hold 150 pairs (about 260 s in)"
  - that: neck_learned.map.centring_time_s.median < 0.4
    why: "phase 4: with its map the neck brings the eyes back within 2 deg of their orbits' centre within 0.4 s of a
      gaze shift (0.16 s; eq. 11's PD before the map fires: 0.60 s; tests/sweep/test_babybot_learning.py: not without
      the map)"
