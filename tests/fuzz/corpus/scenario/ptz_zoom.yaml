# The zoom hold: a person walks toward the rig and away again (1.5 m to 3.4 m, 16 s there and back), drifting
# sideways; each camera's zoom keeps the face at a quarter of the image height while pan and tilt keep the nose
# centred (VISCA cameras at 50 deg/s, as ptz_person_50.yaml). The log has each camera's field of view
# (<camera>_zoom_fovy_deg): it narrows as the person walks away.
name: ptz_zoom
head: ptz_stereo
actuator_override: {axes: [pan, tilt], model: visca, speed_deg_s: 50}
stimulus: {type: person, motion: line, from: [-0.3, -0.35, 1.5], to: [0.3, -0.35, 3.4], period: 16.0}
duration: 32.0
latency: 0.08
tracker: {type: nose}
controller: {type: ptz, preset: paper, kc: 0.4, speed_deg_s: 50, zoom_hold: true, face_fraction: 0.25}
record: {video: true, frames: false}
# Not expected here: the zoom hold's own claims (the face a quarter of the image height, the field of view narrowing
# with distance; test_ptz.cpp) have no figure in metrics.json; and the issue's nose within 4 px on 90% of frontal
# frames (this paper tracker: 13%, on a face held 120 px tall).
expect:
  - that: tracking_3d.in_view_all >= 0.95
    why: "the issue: the nose in both cameras' views on 95% of frames while pan and tilt keep it centred"
  - that: stereo.within_2pct >= 0.9
    why: "the issue: triangulated within 2% of the distance on 90% of the frames frontal to both cameras"
