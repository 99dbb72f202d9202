# ptz_step with the best presets: the same seated person's head jumping 0.7 m to the left at t = 2 s, 2.5 m in front
# of the rig, on the paper's identified plant with the paper's dead time (L = 0.48 s), each departure a named option
# (the README's PTZ section lists them):
# - tracker: BlazeFace in the search window (the cascades on the whole image and where it finds no face), chroma
#   features for k-means with 3 restarts, a 55% nose region centred on BlazeFace's nose keypoint;
# - controller: law absolute (it aims at the target itself, scaled by the plant's DC gain: no loop gain around the
#   dead time, so no type-0 shortfall), triangulation general (from both rays at the cameras' actual poses), one
#   camera's aim kept when the other loses the target, extrapolation over the dead time.
# The paper preset's run: ptz_step (settles at 0.41 of the step, the right camera's nose lost at the end).
name: ptz_step_best
head: ptz_stereo
stimulus: {type: person, motion: step, from: [0.0, -0.3, 2.5], to: [-0.7, -0.3, 2.5], step_time: 2.0}
duration: 30.0
latency: 0.48
tracker: {type: nose, preset: best}
controller: {type: ptz, preset: best, kc: 0.5}
record: {video: true, frames: false}
expect:
  - that: stability.lost == false
    why: "both cameras keep the nose to the end (ptz_step, the paper's tracker, loses the right one's)"
  - that: stability.settled == true
    why: "still within half a degree over the last 10%"
  - that: nose.left.within_4px >= 0.9
    why: "the tip within 4 px of the simulator's nose on 90% of the frames frontal to the left camera (issue 38)"
  - that: nose.right.within_4px >= 0.9
    why: "and on 90% of those frontal to the right one"
  - that: stereo.rel_error_p90 <= 0.02
    why: "the triangulated nose within 2% of its distance on 90% of the frames frontal to both cameras (issue 38)"
  - that: stereo.parallel_within_2pct < 0.5
    why: "the twin: eqs. 3-6 on the raw pixels take the cameras for parallel, which they are not once they turn"
  - that: step_response.eye_deviation_deg.y_final between 15.3 and 16.3
    why: "the absolute law aims at the target itself: the left pan settles on the whole 15.8 deg reference (the paper
      preset's type-0 loop: 0.406 of it, ptz_step), +-3%"
