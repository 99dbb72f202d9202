# babybot_saccades past the paper, learned from nothing by both eyes: the best preset's named departures (local
# linear map units, 12 of them annealed over 300 pairs; ballistic saccades on a braking curve renewed at the gyro's
# rate, aimed again at every frame of their flight; training pairs that include the error left at "foveated"; a
# stiffer closed loop with pursuit; C frozen once exploration has decayed).
name: babybot_saccades_best
head: babybot
duration: 340.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 15, interval: 1.5, approach_time: 1.0, first_hold: 14, distance: 0.8}
tracker: {type: colour, preset: best, eyes: both, lost_frames: 0}
controller_start: 1.0
controller: {type: sensorimotor, preset: best}
record: {video: false}
expect:
  - that: saccades_learned.eyes.left.after.landing_error_deg.median <= 1
    why: "the issue: best's learned saccades land within 1 deg (median gaze error 3 frames after a jump)"
  - that: saccades_learned.eyes.right.after.landing_error_deg.median <= 1
    why: "the same for the right eye"
  - that: saccades_learned.eyes.left.after.foveated_within_3_steps >= 0.9
    why: "the issue: at least 90% of best's learned saccades foveated (< 1 deg) within 3 steps"
  - that: saccades_learned.eyes.right.after.foveated_within_3_steps >= 0.9
    why: "the same for the right eye"
  - that: saccades_learned.eyes.left.trend.ratio < 0.8
    why: "learned, not given: the last 100 trials land clearly closer than the first 100"
  - that: saccades_learned.eyes.right.trend.ratio < 0.8
    why: "the same for the right eye"
