# The PTZ rig's P gain Kc across and beyond its computed stability interval, at the paper's dead time (0.48 s) and a
# shorter one (0.32 s): stability.growth_rate_per_s > 0 where the loop diverges. The loop is studied, not the vision:
# the truth tracker without the image's edge, 160x120 renders, the person 20 m away stepping 0.5 deg so that the
# type-0 loop's large levels near the lower bound stay in front of the cameras. 32 points; the bounds the controller
# computed are in each point's stability.lower/upper(_sampled). scripts/ptz_gain_sweep.py narrows the boundaries
# by bisection on top of this grid.
#   gazelab sweep sweeps/ptz_gain.yaml -j 2        (or --slurm)
name: ptz_gain
scenario: ../scenarios/ptz_step.yaml
set:
  duration: 40
  tracker: {type: truth, every_camera: true, beyond_image: true}
  cameras.width: 160
  cameras.height: 120
  record.video: false
  stimulus.from: [0.159, -0.003, 20.0]
  stimulus.to: [-0.016, -0.003, 20.0]
axes:
  latency: [0.32, 0.48]
  controller.kc: [-1.0, -0.8, -0.76, -0.7, -0.5, -0.2, 0.2, 0.5, 0.8, 0.95, 1.0, 1.05, 1.15, 1.3, 1.45, 1.6]
figures: [stability.growth_rate_per_s, stability.final_ripple_deg, stability.upper_sampled, stability.lower_sampled]
