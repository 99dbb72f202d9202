# The PTZ stereo rig's step response (the PTZ nose-tracking paper, Sec. III): a seated person's head jumps 0.7 m to
# the left at t = 2 s (about 16 deg of pan), 2.5 m in front of the rig. Both cameras aim at the triangulated nose
# through the paper's P law (eq. 7) around its identified plant G(s) = 2.38 e^(-Ls) / (0.84 s^2 + s + 1.74), the
# dead time L = 0.48 s the loop's latency. Kc = 0.5 lies inside the stability interval (-0.731 < Kc < 1.017 for the
# continuous loop; < 0.9845 for this one, whose law acts once a frame): the plant is type 0, so the cameras settle
# at 1.368 Kc / (1 + 1.368 Kc) = 0.41 of the step (the paper preset). `gazelab check` prints the interval.
name: ptz_step
head: ptz_stereo
stimulus: {type: person, motion: step, from: [0.0, -0.3, 2.5], to: [-0.7, -0.3, 2.5], step_time: 2.0}
duration: 30.0
latency: 0.48
tracker: {type: nose}
controller: {type: ptz, preset: paper, kc: 0.5}
record: {video: true, frames: false}
# Not expected here, the issue's bounds that the paper preset's tracker misses: nose within 4 px on 90% of frontal
# frames (here 74%), triangulated within 2% on 90% (60%); tracker.preset=best with controller.preset=best meets
# them (99.7%, 100%; test_ptz.cpp).
expect:
  - that: step_response.eye_deviation_deg.y_final between 6.2 and 6.6
    why: "type 0: the left pan settles at 1.368 Kc / (1 + 1.368 Kc) = 0.406 of the 15.8 deg reference (the nose
      0.7 m left at 2.42 m), 6.42 deg; +-3% (test_ptz.cpp)"
  - that: stability.final_ripple_deg <= 0.5
    why: "settled: still within half a degree over the last 10% (test_ptz.cpp; the report's settled)"
  - that: stability.growth_rate_per_s < 0
    why: "Kc = 0.5 lies inside the loop's stable interval (see the top), so the motion dies away"
  - that: -0.7320 <= stability.lower <= -0.7300
    why: "the DC condition a0 + k Kc > 0: Kc > -1.74 / 2.38 = -0.7311 (the paper prints -16.4754; ptz-rig.md)"
  - that: 1.0160 <= stability.upper <= 1.0175
    why: "the continuous-time upper bound at L = 0.48 s: 1.0168 (ptz-rig.md)"
  - that: 0.9840 <= stability.upper_sampled <= 0.9850
    why: "the law acting once a frame at 25 Hz with 12 frames of delay: 0.9845 (ptz-rig.md)"
