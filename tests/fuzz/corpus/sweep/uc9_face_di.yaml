# Democratic Integration's two adaptation rates on the face scenario (Kim, Lau & Triesch; Triesch & von der
# Malsburg): alpha_reliability (how fast each cue's weight follows its quality, 0.1 by default) and alpha_cue (how
# fast each cue's prototype follows the estimate, 0.05), each over a decade. 9 points.
#   gazelab sweep sweeps/uc9_face_di.yaml -j 2
name: uc9_face_di
scenario: ../scenarios/uc9_face.yaml
set: {record.video: false, record.frames: false}
axes:
  tracker.alpha_reliability: [0.03, 0.1, 0.3]
  tracker.alpha_cue: [0.015, 0.05, 0.15]
figures: [tracking.precision_5px, tracking.mean, tracking.lost, tracking.p95]
