# babybot_development with the best preset: the paper's phases from nothing, each with best's named departures (see
# babybot_saccades_best); scripts/learn_babybot.sh writes its learned.json as models/heads/babybot/learned.json.
# Here 10 minutes; the paper's hour: --set duration=3600.
name: babybot_development_best
head: babybot
duration: 600.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 15, interval: 1.5, approach_time: 1.0, first_hold: 14, distance: 0.8}
tracker: {type: colour, preset: best, eyes: both, lost_frames: 0}
controller_start: 1.0
controller: {type: sensorimotor, preset: best, neck: true, vor: true,
             neck_after_map_samples: 150, neck_predicted: true, neck_map: true}
record: {video: false}
expect:
  - that: learning.jacobian_error_at_steps.10 < 0.3
    why: "phase 1, Fig. 8: C from 0 is stable after about ten steps (the issue's bound: 0.3)"
  - that: learning.jacobian_error_at_steps.200 < 0.15
    why: "phase 1 on the log-polar centroid: 0.114 here, the stiffer loop's pairs included (best's bound of 0.05 is
      met on the Cartesian centroid: babybot_jacobian_best, 0.037)"
  - that: learning.eyes.right.jacobian_error_at_steps.200 < 0.15
    why: "the right eye learns its own C as precisely (0.112)"
  - that: saccades_learned.eyes.left.after.trials >= 100
    why: "phase 2: the left eye's map fires (40 pairs) and goes on learning"
  - that: saccades_learned.eyes.right.after.trials >= 100
    why: "and the right eye's"
  - that: neck_learned.phase_from_s <= 400
    why: "phase 3 begins once both eyes' maps hold 150 pairs (about 260 s in)"
  - that: neck_learned.map.centring_time_s.median < 0.4
    why: "phase 4: with its map the neck brings the eyes back within 2 deg of their orbits' centre within 0.4 s of a
      gaze shift (0.16 s; eq. 11's PD before the map fires: 0.58 s)"
