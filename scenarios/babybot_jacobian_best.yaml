# babybot_jacobian past the paper. One departure, named: the colour tracker segments the Cartesian image
# (tracker.logpolar: false, 128 px wide) instead of the log-polar one. On 32 x 64 cells a segmented boundary cell
# counts whole, and outer cells are larger, so the log-polar centroid moves about 14% more than the target does;
# that bias ends in C.
name: babybot_jacobian_best
head: babybot
duration: 10.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 10, interval: 1000, approach_time: 1.0, distance: 0.8}
tracker: {type: colour, preset: best, logpolar: false, width: 128}
controller_start: 1.5
controller: {type: sensorimotor, preset: best, saccades: false, second_eye: false}
expect:
  - that: learning.jacobian_error_at_steps.10 < 0.3
    why: "Fig. 8: stable values after about ten steps of learning C from 0 (the issue's bound: 0.3)"
  - that: learning.jacobian_error_at_steps.200 < 0.05
    why: "Fig. 8: precise convergence after about 200 steps of 40 ms (the issue's bound for best: 0.05; 0.037 here),
      once the Cartesian centroid has removed the log-polar bias"
  - that: learning.jacobian_error_at_steps.final < 0.05
    why: "converged: C stays that precise to the end of the run, exploration decayed (the same bound)"
