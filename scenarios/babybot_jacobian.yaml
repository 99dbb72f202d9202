# Babybot, Fig. 8: the inverse image Jacobian C learned by recursive least squares from C = 0 (eq. 9). The toy slides
# in and holds still; exploration noise (80 deg/s, halving every 100 steps) drives the eyes while C is fitted to
# (retinal change, joint change) pairs of each 40 ms step. The log's jacobian_error compares C with the simulator's
# true inverse Jacobian at the current pose. The paper preset fits J from the pairs (the object's displacement against
# the joints') and inverts it (eq. 8), segmenting on the log-polar image.
name: babybot_jacobian
head: babybot
duration: 10.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 10, interval: 1000, approach_time: 1.0, distance: 0.8}
tracker: {type: colour}
controller_start: 1.5
controller: {type: sensorimotor, preset: paper, saccades: false, second_eye: false}
# This preset: 0.143 after 10 steps, 0.085 after 200 (C regressed the other way, rls.fit: inverse: 0.218 and 0.218).
expect:
  - that: learning.jacobian_error_at_steps.10 < 0.3
    why: "Fig. 8: stable values after about ten steps of learning C from 0 (the issue's bound: 0.3)"
  - that: learning.jacobian_error_at_steps.200 < 0.1
    why: "Fig. 8: precise convergence after about 200 steps of 40 ms (the issue's bound: 0.1)"
