# Face tracking (Sec. 5.4, Fig. 7 and 8 of Kim, Lau & Triesch): a face moves side to side in front of the head;
# the colour cue starts at skin colour; a skin-coloured distractor crosses the view in front of the face. The head
# watches for the first second (motion is then a good cue) and tracks after that (motion becomes useless).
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
tracker: {type: democratic, target: face}
controller:
  type: partitioned
  predictor: true
  binocular: vergence
  gains: {vergence: [0.15, 0.1]}   # twice Table 2's K_P: see uc9_vergence.yaml
rig: rigs/sim.yaml
record: {video: true}  # frames (PNG, for gazelab replay) on request: --set record.frames=true
expect:
  - that: tracking.precision_10px >= 0.9
    why: "the estimate stays on the face while the distractor crosses: within 8 px on 90% of frames
      (test_uc9_tracking.cpp), so within 10 px on at least as many"
  - that: gaze.neck_deviation_deg.max_abs >= 1
    why: "the head tracks after the first second: the neck turns by over 1 deg (test_uc9_tracking.cpp)"
