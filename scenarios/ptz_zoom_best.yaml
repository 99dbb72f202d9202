# ptz_zoom with the best presets: the person walking toward the rig and away (1.5 m to 3.4 m), each camera's zoom
# holding the face at a quarter of the image height. Departures, each a named option (the README's PTZ section):
# - tracker: BlazeFace in the search window, so the face is seen on every frame;
# - controller: law absolute, triangulation general, the monocular fallback, prediction over the dead time, and
#   zoom_from_position: each frame's zoom correction starts from the zoom the camera reports. The paper preset's
#   (from the zoom last commanded, an integral law) winds up while the zoom drive slews once the face is seen on
#   every frame, and rings (spread 2.7; its twin in tests/scenario/test_ptz.cpp).
name: ptz_zoom_best
head: ptz_stereo
actuator_override: {axes: [pan, tilt], model: visca, speed_deg_s: 50}
stimulus: {type: person, motion: line, from: [-0.3, -0.35, 1.5], to: [0.3, -0.35, 3.4], period: 16.0}
duration: 32.0
latency: 0.08
tracker: {type: nose, preset: best}
controller: {type: ptz, preset: best, kc: 0.4, speed_deg_s: 50, zoom_hold: true, face_fraction: 0.25}
record: {video: true, frames: false}
expect:
  - that: zoom.face_share_median between 0.2 and 0.3
    why: "the zoom holds the face at the quarter of the image height it aims at (face_fraction 0.25), +-0.05"
  - that: zoom.face_share_spread < 1.4
    why: "and holds it there: the face's height varies by less than 1.4x (90th over 10th percentile) where the
      distance alone would make it 2.3x (the twin without the zoom hold, test_ptz.cpp)"
  - that: zoom.fovy_far_over_near < 0.6
    why: "the field of view narrows as the person walks away: at the far end less than 0.6 of what it is near"
  - that: tracking_3d.in_view_all >= 0.95
    why: "pan and tilt keep the nose in both views on 95% of frames meanwhile"
