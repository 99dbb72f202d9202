# Face tracking (Sec. 5.4, Fig. 7 and 8 of Kim, Lau & Triesch), the paper preset (uc9_step.yaml says what it
# takes): a face moves side to side in front of the head; the colour cue starts at skin colour, the ColorChecker's
# light skin (tracker.target: face; never the renderer's material). The head watches for the first second (motion
# is then a good cue) and tracks after that (motion becomes useless: Fig. 7).
# The paper reports no other skin-coloured object in its scene, and warns that colour alone is not enough if one
# is present. Ours crosses in front of the face from 3 s when switched on (--set distractor.enabled=true): the paper
# preset holds this photograph through it (99% of frames within 8 px), where colour and motion alone lose the face
# to it (19%; Uc9Face.ThePaperPresetHoldsTheFaceAsTheDistractorCrosses and its twin). On most faces of the corpus it
# does not (README).
# uc9_face_best.yaml runs with it on.
head: uc9
stimulus:
  type: face
  distance: 1.0
  path: {type: line, from: [-0.3, 0.0], to: [0.3, 0.0], period: 8}
distractor: {enabled: false, distance: 0.8, start: 3.0, speed: 0.5, from_u: 1.2, to_u: -1.2, v: -0.05}
cameras: {width: 160, height: 120, fps: 30}
physics: {timestep: 0.001}
latency: 0.02
duration: 10
controller_start: 1.0
seed: 1
tracker: {type: democratic, target: face, estimate: argmax, shape_start: blend}   # see uc9_step.yaml
controller:
  type: partitioned
  predictor: true
  neck_compensation: false
  binocular: vergence
rig: rigs/sim.yaml
record: {video: true}  # frames (PNG, for gazelab replay) on request: --set record.frames=true
expect:
  - that: tracking.precision_10px >= 0.9
    why: "the estimate stays on the face: within 8 px on 90% of frames (test_uc9_tracking.cpp), so within 10 px
      on at least as many"
  - that: gaze.neck_deviation_deg.max_abs >= 1
    why: "the head tracks after the first second: the neck turns by over 1 deg (test_uc9_tracking.cpp)"
