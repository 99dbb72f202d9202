# ptz_person_50 (Fig. 6 of the PTZ nose-tracking paper at 50 deg/s) with the best presets' departures, each a named
# option of the nose tracker or the PTZ controller (the README's PTZ section lists them):
# - tracker: chroma features for k-means with 3 restarts, a 55% nose region, finer scales (1.05) and a hit number of
#   2, the profile cascade only where the frontal one misses, a scale band of 1.3 in the search window, and
#   reacquire_frames 2: a run of misses (a head turned to profile, past what the cascades know) searches the last
#   head's window, and the whole image only every third frame, instead of the whole image on every frame. Over this
#   walk the two 640x480 cameras' trackers take 51 ms a frame with it and 112 ms without it (reacquire_frames: 0),
#   the nose in both views on 99.0% of frames against 98.5% (README);
# - controller: law absolute (it aims at the target itself, scaled by the plant's DC gain), triangulation general
#   (from both rays at the cameras' actual poses), one camera's aim kept when the other loses the target, and
#   extrapolation over the dead time (predict_s).
name: ptz_person_50_best
head: ptz_stereo
actuator_override: {axes: [pan, tilt], model: visca, speed_deg_s: 50}
stimulus: {type: person, motion: walk, centre: [0.2, -0.35, 2.2], radius: 1.2, speed: 0.6, turn_deg: 90, turn_period: 12}
duration: 40.0
latency: 0.08
seed: 3
tracker: {type: nose, preset: best}
controller: {type: ptz, preset: best, kc: 0.4, speed_deg_s: 50}
record: {video: true, frames: false}
expect:
  - that: tracking_3d.in_view_all >= 0.95
    why: "the issue: the nose in both cameras' views on 95% of frames (the twin without control, test_ptz.cpp: below
      90%)"
  - that: stereo.within_2pct >= 0.9
    why: "the triangulated nose within 2% of its distance on 90% of the frames frontal to both cameras"
  - that: stereo.all_within_2pct >= 0.8
    why: "the issue: within 2% on 80% of all frames with the nose in both views, profile heads included"
  - that: stability.saturated == false
    why: "the controller holds its reference in the experiment's ranges, far from 150 deg"
