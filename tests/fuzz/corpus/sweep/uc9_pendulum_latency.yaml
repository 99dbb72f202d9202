# What the processing latency costs the pendulum pursuit: the loop's dead time from none to five frames at 30 Hz.
# The partitioned controller's predictor is tuned for the shipped 20 ms. 6 points.
#   gazelab sweep sweeps/uc9_pendulum_latency.yaml -j 2
name: uc9_pendulum_latency
scenario: ../scenarios/uc9_pendulum.yaml
set: {record.video: false, record.frames: false}
axes:
  latency: [0.0, 0.02, 0.0667, 0.1, 0.1333, 0.1667]
figures: [oscillation.gain, oscillation.phase_deg, oscillation.rms_retinal_error, tracking.precision_5px]
