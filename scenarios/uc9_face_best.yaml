# uc9_face (Sec. 5.4, Fig. 7 and 8 of Kim, Lau & Triesch) with the best preset's departures from the paper, each a
# named option (uc9_pendulum_best.yaml says what each does): the tracker's whole-template shape start
# (tracker.shape_start), its sub-pixel read-out (tracker.subpixel; while the skin-coloured distractor crosses in
# front, the region it merges with is set aside and the last offset from eq. 2's estimate stands in), predictive
# pursuit (controller.predictive) and the neck's efference copy (controller.neck_compensation); and for faces:
# - tracker.motion_interval 3: the motion cue differences frames 3 apart. The face moves at most 0.7 px a frame,
#   and a face of flat skin leaves between consecutive frames a sliver of difference too thin to agree with the
#   colour cue, so that nothing is detected until the distractor comes (at 1: f1, f2, f4, f6 and f7, README);
# - tracker.brightness_width 255: no brightness check on the colour cue. Rendered here, the corpus's skin spans
#   Y 90-206 (f6, type VI, to f1, type I) while its hue stays within 2.1-2.3 rad; the paper's sigma_Y (our 70
#   either side of the ColorChecker prior's 161) refuses faces and lights far from it (at 70: f3, f6, f7 and both
#   changed intensities, README). What it costs: the brown floor, at skin's hue and saturation and Y 77, is a
#   colour match too, and f6's estimate, once the distractor has pulled it off the face, settles there (README);
# - tracker.alpha_cue 0.02 (the paper's 0.05): the colour and shape models follow the estimate more slowly. The
#   distractor covers the face for about 15 frames; at 0.05 a model keeps 0.95^15 = 46% of the face's by the end
#   of it and DI followed the distractor away (on f1, f3, f4, f6 and the side light), at 0.02 it keeps 74% and
#   the face is held;
# - tracker.world_prediction and tracker.occlusion_hold: the prediction cue extrapolates the estimates as directions
#   in the world (through the camera's pose from the joints) instead of in the image, and while the distractor has
#   merged with the face's colour region the estimate coasts on the face's direction at its rate before the merge,
#   with DI's reliabilities and models left as they were. Without them the crossing is a toss-up: the estimate rides
#   the distractor for a few frames, and the image's prediction, fed the eyes' own motion, carries the head after it
#   (without both, f6 at 0.89, and lost at lead_s 0.03 and 0.07; with the world's prediction alone, 4 faces lost at
#   0.05; README).
# The distractor is on (the paper reports none in its scene: uc9_face.yaml). `gazelab replay RUN --tracker democratic`
# scores the read-out on its frames (--set record.frames=true).
head: uc9
stimulus:
  type: face
  distance: 1.0
  path: {type: line, from: [-0.3, 0.0], to: [0.3, 0.0], period: 8}
distractor: {distance: 0.8, start: 3.0, speed: 0.5, from_u: 1.2, to_u: -1.2, v: -0.05}
cameras: {width: 160, height: 120, fps: 30}
physics: {timestep: 0.001}
latency: 0.02
duration: 10
controller_start: 1.0
seed: 1
tracker: {type: democratic, target: face, estimate: centroid, shape_start: whole, subpixel: true, motion_interval: 3,
  brightness_width: 255, alpha_cue: 0.02, world_prediction: true, occlusion_hold: true}
controller:
  type: partitioned
  predictive: true       # see uc9_pendulum_best.yaml
  lead_s: 0.06
  pursuit_accel: 10
  pursuit_noise_px: 0.2
  neck_compensation: true
  binocular: vergence
  gains: {vergence: [0.15, 0.1]}   # twice Table 2's K_P: see uc9_vergence.yaml
rig: rigs/sim.yaml
record: {video: true}  # frames (PNG, for gazelab replay) on request: --set record.frames=true
expect:
  - that: tracking.precision_2px >= 0.9
    why: "the sub-pixel read-out: within 2 px of the face's centre on 90% of frames, the distractor's crossing
      included (issue 11; replayed on the recorded frames in test_replay.cpp, where the paper's read-out misses it)"
  - that: tracking.mean <= 1.0
    why: "the sub-pixel read-out: a mean centre error of at most 1 px (issue 11; CSRT's 0.6 px)"
  - that: tracking.precision_10px >= 0.9
    why: "the estimate stays on the face while the distractor crosses (test_uc9_tracking.cpp: Uc9/FacesAndLight holds
      each corpus face and light to 8 px on 90% of frames)"
  - that: gaze.neck_deviation_deg.max_abs >= 1
    why: "the head tracks after the first second, as in uc9_face.yaml: the neck turns by over 1 deg"
