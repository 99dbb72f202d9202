# Fig. 6 of the PTZ nose-tracking paper: the walking person of ptz_person_50 followed at the three camera speeds
# the paper tried, 30, 50 and 70 deg/s. The speed is the cameras': every absolute move the controller sends carries
# it (controller.speed_deg_s), and the visca actuator model makes a move sent without one (a hold) at the same speed
# (actuator_override.speed_deg_s follows the axis). sweep.csv gives each speed's share of frames with the nose in
# both views, the pan and tilt lags, the nose and triangulation figures; the points are run for their metrics only,
# so one speed's Fig. 6 panel (pan and tilt against the nose's direction) is the report of `gazelab run
# scenarios/ptz_person_50.yaml --set controller.speed_deg_s=30 --set actuator_override.speed_deg_s=30`. The best
# presets: controller.preset: best and tracker.preset: best under set:. ptz_person_50 is the middle point and the
# only one the shipped suite runs (its expect: list is not checked at 30 and 70 deg/s).
# The paper preset (as ptz_person_50 says, it loses the person for good once its tracker misses a profile head), at
# 30 and 70 deg/s: the nose in both views on 91.9% and 79.3% of frames, within 4 px on 63.7% and 67.9% of frontal
# frames, triangulated within 2% on 75% and 82%; the best presets: 99.7% and 99.3%, 97% and 96%, 99% and 98%
# (README).
#   gazelab sweep sweeps/ptz_person_speeds.yaml -j 2        (or --slurm)
name: ptz_person_speeds
scenario: ../scenarios/ptz_person_50.yaml
set:
  record.video: false
axes:
  controller.speed_deg_s: [30, 50, 70]
follow:
  actuator_override.speed_deg_s: controller.speed_deg_s
figures: [tracking_3d.in_view_all, tracking_3d.pan_lag_s, tracking_3d.tilt_lag_s, nose.within_4px, stereo.within_2pct]
