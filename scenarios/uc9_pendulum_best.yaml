# uc9_pendulum (Fig. 6 right of Kim, Lau & Triesch) with the best preset's departures from the paper, each a named
# option:
# - tracker.subpixel: the target reported is the centroid of the colour model's unblurred membership around eq. 2's
#   estimate, not the blurred result map's peak. `gazelab replay RUN --tracker democratic` on its frames (--set
#   record.frames=true) scores it against the recorded truth;
# - controller.predictive: a Kalman filter per axis follows the ball's direction (the measured gaze plus the retinal
#   error) and the eyes go where it will be lead_s ahead, in eq. 6's place;
# - controller.renew: between frames each eye's command is renewed, the frame's advanced at the filter's rate, so
#   each servo takes an up-to-date aim on its own slot of the 22.5 ms serial line instead of a frame's step whose
#   start waits on that slot (0-22.5 ms at 79 deg/s is up to 1.8 deg). lead_s 0.04 s: the 20 ms latency and about
#   20 ms for the servo to take and make a renewal (swept in the README; 0.06 without renewals, with half a frame);
# - controller.gains.neck_horizontal [0.0378, 0.1], twice Table 2's K_P: the neck takes more of the +-25 deg swing,
#   so the right eye no longer runs into its +-19 deg range at the swing's ends (on 29 of 210 frames at Table 2's);
# - tracker.estimate: centroid (eq. 2's estimate the centroid of the result map's top 10%, not its argmax) and
#   tracker.shape_start: whole (the shape template taken whole from an agreed, still patch, not blended in from an
#   arbitrary one): DI's defaults. The paper preset (uc9_step.yaml) sets them back to blend and argmax; the bare
#   argmax holds a resting ball on its colour plateau's edge (3.7 px off, against the centroid's 1.7 px);
# - controller.neck_compensation: the neck's efference copy;
# - each eye its own tracker and its own pursuit (binocular: both_eyes, the paper's Sec. 4.2), since vergence on
#   the disparity at the left image's centre acts only on a still target.
head: uc9
stimulus:
  type: pendulum
  length: 1.0        # m: period 2.006 s
  distance: 0.56     # m: the 67 mm ball spans about 10 px
  amplitude_px: 40
cameras: {width: 160, height: 120, fps: 30}
physics: {timestep: 0.001}
latency: 0.02
duration: 10
controller_start: 0.5
seed: 1
tracker: {type: democratic, target: ball, estimate: centroid, shape_start: whole, subpixel: true, eyes: both}
controller:
  type: partitioned
  predictive: true
  renew: true
  lead_s: 0.04
  pursuit_accel: 10
  pursuit_noise_px: 0.2
  neck_compensation: true
  binocular: both_eyes
  gains: {neck_horizontal: [0.0378, 0.1]}
rig: rigs/sim.yaml
record: {video: true}
expect:
  - that: tracking.frames == 300
    why: "the ball stays in the left eye's view on all 300 frames, as in uc9_pendulum.yaml"
  - that: tracking.precision_2px >= 0.9
    why: "the sub-pixel read-out: within 2 px of the ball's centre on 90% of frames (issue 11; replayed on the
      recorded frames in test_replay.cpp, where the paper's read-out misses it)"
  - that: tracking.mean <= 1.0
    why: "the sub-pixel read-out: a mean centre error of at most 1 px (issue 11; CSRT's 0.6-0.8 px)"
  - that: oscillation.gain between 0.9 and 1.1
    why: "predictive pursuit: the gaze follows the swing at unity gain, as human smooth pursuit does at 0.5 Hz
      (issue 11; the paper preset follows at 0.92 and the efference copy alone at 0.71, both lagging 42-43 deg)"
  - that: oscillation.phase_deg between -10 and 10
    why: "predictive pursuit: the gaze within 10 deg of the swing's phase (issue 11; the paper preset lags 42 deg)"
  - that: oscillation.rms_retinal_error <= 3
    why: "predictive pursuit: at most 3 deg of RMS retinal error (issue 11; the paper's PD leaves 12.5 deg)"
