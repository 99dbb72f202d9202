# Fig. 6 of the PTZ nose-tracking paper at a camera speed of 50 deg/s: a person walks about the room in front of the
# rig in no set pattern (a random walk at 0.6 m/s rms within 1.2 m of a point 2.2 m away), turning between frontal and profile every
# 12 s. The cameras are what a real EVI-D70 does (the visca actuator model: absolute moves at 50 deg/s, one VISCA
# round trip late); the processing latency is 0.08 s (two frames: face, nose and triangulation). A position camera
# has no plant input to set, so the paper preset's P law moves it by Kc of the error from where it is (law: auto
# -> increment). The report draws the reference (the nose's direction) against pan and tilt (Fig. 6) and gives
# the share of frames with the nose in view and each camera's lag. sweeps/ptz_person_speeds.yaml runs it at the
# paper's three speeds, 30, 50 and 70 deg/s.
name: ptz_person_50
head: ptz_stereo
actuator_override: {axes: [pan, tilt], model: visca, speed_deg_s: 50}
stimulus: {type: person, motion: walk, centre: [0.2, -0.35, 2.2], radius: 1.2, speed: 0.6, turn_deg: 90, turn_period: 12}
duration: 40.0
latency: 0.08
seed: 3
tracker: {type: nose}
controller: {type: ptz, preset: paper, kc: 0.4, speed_deg_s: 50}
record: {video: true, frames: false}
# Not expected here, the issue's bounds that the paper preset misses (its tracker misses profile heads, and the loop
# holds its last command through each miss for up to hold_s, 1 s, then stops): nose in both views on 95% of frames
# (here 91.2%), nose within 4 px on 90% of frontal frames (62.7%), triangulated within 2% on 90% (80.7%); the best
# presets meet the first and the last (test_ptz.cpp).
expect:
  - that: stability.saturated == false
    why: "the controller holds its reference in the experiment's ranges, pan -40..60 deg and tilt -10..45
      (ptz-rig.md), far from 150 deg"
  - that: stereo.parallel_within_2pct <= 0.5
    why: "eqs. 3-6 on the raw pixels take the cameras for parallel, which they are not once they turn to the nose
      (test_ptz.cpp: below 0.5)"
