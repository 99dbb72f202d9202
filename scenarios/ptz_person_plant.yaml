# Fig. 6's experiment on the paper's own plant: the walk of ptz_person_50 (a person walking about in no set pattern,
# turning between frontal and profile every 12 s), with the cameras the identified G(s) = 2.38 e^(-Ls) / (0.84 s^2 +
# s + 1.74) at the paper's L = 0.48 s (the head's default actuator model), and the paper's law u = Kc e at Kc = 0.5,
# inside the stable interval (gazelab check). The tracker is best's, so that the loop alone is judged: the paper's
# loses a profile head on either plant (ptz_person_50). The plant is type 0: the loop settles at 1.368 Kc / (1 +
# 1.368 Kc) = 0.41 of any reference, so the cameras turn less than half way to the nose: enough to keep it in both
# views on most frames of this walk (96%), never enough to centre it, and behind the 0.48 s dead time and the plant's
# slow dynamics the cameras lag the nose by over a second (measured: 1.16 s, 12.6 deg rms; on the VISCA cameras
# of ptz_person_50_best, 0.04 s and 1.9 deg). `--set controller.preset=best` (law absolute, which centres a step on
# this plant: ptz_step_best) does no better here (92% in view, 13.8 deg rms): on this plant the dead time, not the
# law, bounds how closely a walk is followed.
name: ptz_person_plant
head: ptz_stereo
stimulus: {type: person, motion: walk, centre: [0.2, -0.35, 2.2], radius: 1.2, speed: 0.6, turn_deg: 90, turn_period: 12}
duration: 40.0
latency: 0.48
seed: 3
tracker: {type: nose, preset: best}
controller: {type: ptz, preset: paper, kc: 0.5}
record: {video: false, frames: false}
expect:
  - that: tracking_3d.in_view_all >= 0.9
    why: "turning 41% of the way to the nose keeps it in both views on most frames of this walk (measured 96%)"
  - that: tracking_3d.pan_lag_s >= 0.5
    why: "the 0.48 s dead time and the plant's own dynamics (its resonance at 0.23 Hz) put the cameras over a second
      behind the nose (measured 1.16 s; ptz_person_50_best on VISCA cameras, 0.04 s)"
  - that: stability.saturated == false
    why: "the pan and tilt stay in the experiment's ranges (pan -40..60, tilt -10..45 deg)"
