# Six points: three noise levels of the truth tracker, two seeds each.
name: six
scenario: base.yaml
axes:
  tracker.noise_px: [0.5, 1.5, 3.0]
seeds: [1, 2]
figures: [tracking.mean, tracking.precision_2px]
