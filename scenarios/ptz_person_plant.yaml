# Fig. 6's experiment on the paper's own plant: the walk of ptz_person_50 (a person walking about in no set pattern,
# turning between frontal and profile every 12 s), with the cameras the identified G(s) = 2.38 e^(-Ls) / (0.84 s^2 +
# s + 1.74) at the paper's L = 0.48 s (the head's default actuator model), and the paper's law u = Kc e at Kc = 0.5,
# inside the stable interval (gazelab check). The tracker is best's, so that the loop alone is judged: the paper's
# loses a profile head on either plant (ptz_person_50). The plant is type 0: the loop settles at 1.368 Kc / (1 +
# 1.368 Kc) = 0.41 of any reference, so the cameras turn less than half way to the nose; once the person walks
# more than about 17 deg off the rig's axis the nose leaves the left image's edge (24 deg of half field) and the
# loop, which aims only at what both cameras see, loses it. `--set controller.preset=best` (law absolute: u =
# (q + e) / G(0), the target's direction itself) keeps the nose in view on the same plant.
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
  - that: stability.saturated == false
    why: "the pan and tilt stay in the experiment's ranges (pan -40..60, tilt -10..45 deg)"
