# babybot_jacobian past the paper. One departure, named: the colour tracker segments the Cartesian image
# (tracker.logpolar: false, 128 px wide) instead of the log-polar one. On 32 x 64 cells a segmented boundary cell
# counts whole, and outer cells are larger, so the log-polar centroid moves about 14% more than the target does;
# that bias ends in C.
name: babybot_jacobian_best
head: babybot
duration: 10.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 10, interval: 1000, approach_time: 1.0, distance: 0.8}
tracker: {type: colour, logpolar: false, width: 128}
controller_start: 1.5
controller: {type: sensorimotor, preset: best, saccades: false, second_eye: false}
