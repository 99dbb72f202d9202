// The PTZ stereo rig (models/heads/ptz_stereo/) through its shipped scenarios, judged on the simulator's ground
// truth: the paper's P loop around the identified plant settles at the type-0 level, and above the sampled bound it
// diverges with the paper's tracker in the loop, the zoom holds the face's size; and the same step through emulated
// VISCA cameras (the loop alone, on the truth tracker). Each behaviour has its switched-off twin. What the best
// presets' runs show as shipped (the nose within 4 px and triangulated within 2%, a walking person kept in both
// views) is in ptz_step_best's and ptz_person_50_best's expect: lists, which the shipped suite checks; their twins
// are here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "scenario_trace.hpp"

namespace gazelab {
namespace {

double mean_of(const std::vector<double>& v, size_t from, size_t to) {
  double s = 0;
  int n = 0;
  for (size_t k = from; k < to && k < v.size(); ++k)
    if (!std::isnan(v[k])) s += v[k], ++n;
  return n ? s / n : std::nan("");
}

double span_of(const std::vector<double>& v, size_t from, size_t to) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = from; k < to && k < v.size(); ++k) lo = std::min(lo, v[k]), hi = std::max(hi, v[k]);
  return hi - lo;
}

// The type-0 loop's level: G(0) Kc / (1 + G(0) Kc) of the reference, G(0) = 2.38 / 1.74.
double level(double kc) { return 2.38 / 1.74 * kc / (1.0 + 2.38 / 1.74 * kc); }

// The dominant pan over the last 3 s against the reference there (the nose's direction as the loop measures it).
void expect_type_zero_level(const test::ScenarioTrace& tr, double kc) {
  const size_t end = tr.size(), from = tr.at(tr["t"].back() - 3.0);
  const double ref = mean_of(tr["left_ref_pan_deg"], from, end);
  ASSERT_GT(std::abs(ref), 10.0);  // the step: about 16 deg of pan
  EXPECT_NEAR(mean_of(tr["left_pan_pos"], from, end) / ref, level(kc), 0.03 * level(kc));
  EXPECT_LT(span_of(tr["left_pan_pos"], from, end), 0.5);  // settled: still within half a degree
}

// The loop is studied here, not the vision: the truth tracker at 160x120 (the same 4:3 frame and field of view as
// 640x480), and no video, so nothing is rendered at all. The shipped ptz_step, nose tracker and 640x480 cameras,
// holds the same level in its expect: list (tests/sweep/test_shipped_suite.py runs it).
const std::vector<std::string> loop_only = {"tracker={type: truth, every_camera: true}", "cameras.width=160",
                                            "cameras.height=120", "record.video=false"};

std::vector<std::string> with(std::vector<std::string> overrides, const std::vector<std::string>& more) {
  overrides.insert(overrides.end(), more.begin(), more.end());
  return overrides;
}

TEST(Ptz, ThePaperLoopSettlesAtTheTypeZeroLevel) {
  const auto tr = test::run_trace("ptz_step.yaml", loop_only);
  expect_type_zero_level(tr, 0.5);
  // The continuous-time and sampled-data intervals the controller computed for this loop.
  EXPECT_NEAR(tr["kc_lower"][0], -0.7311, 1e-4);
  EXPECT_NEAR(tr["kc_upper"][0], 1.0168, 1e-4);
  EXPECT_NEAR(tr["kc_upper_sampled"][0], 0.9845, 1e-4);
}

TEST(Ptz, TheSameStepThroughEmulatedViscaCamerasSettlesAtTheSameLevel) {
  // Every command as real VISCA bytes at 9600 baud to an emulated chain of two EVI-D70s whose decoded absolute moves
  // drive the identified plants. The line adds its own dead time (two cameras' moves and ACKs fill most of a
  // frame), so the loop rings longer: 45 s instead of 30.
  const auto tr =
      test::run_trace("ptz_step.yaml", with(loop_only, {"duration=45", "record.video=false"}), "ptz_emulated.yaml");
  expect_type_zero_level(tr, 0.5);
}

TEST(Ptz, AGainAboveTheSampledBoundDoesNotSettle) {
  // The twin: Kc = 1.05 (inside the paper's continuous interval, outside this loop's) oscillates ever wider.
  const auto tr = test::run_trace("ptz_step.yaml", with(loop_only, {"controller.kc=1.05"}));
  const double early = span_of(tr["left_pan_pos"], tr.at(5.0), tr.at(11.4));
  const double late = span_of(tr["left_pan_pos"], tr.at(20.0), tr.at(26.4));
  EXPECT_GT(late, 1.2 * early) << early << " " << late;
}

// The paper's loop with the paper's tracker in it (the nose tracker's paper preset on the 640x480 cameras): the right
// camera's frontal cascade misses about a fifth of its frames, and through each miss the controller holds its last
// command (hold_s, the paper's hold). The oscillation's swing over 5-11.4 s (two of its periods) against 23.6-30 s.
struct Swings {
  double early, late;
  int held, stopped;
};
Swings swings_with_the_papers_tracker(const std::vector<std::string>& overrides) {
  const auto tr = test::run_trace("ptz_step.yaml", with({"record.video=false"}, overrides));
  Swings s{span_of(tr["left_pan_pos"], tr.at(5.0), tr.at(11.4)), span_of(tr["left_pan_pos"], tr.at(23.6), tr.size()), 0,
           0};
  for (size_t k = 0; k < tr.size(); ++k) {
    s.held += tr["right_held"][k] == 1.0;
    s.stopped += tr["safety_stopped"][k] == 1.0;
  }
  return s;
}

TEST(Ptz, WithThePapersTrackerAGainAboveTheSampledBoundDiverges) {
  // Kc = 1.005: above this loop's bound (0.9845), inside the paper's continuous one (1.0164).
  const Swings s = swings_with_the_papers_tracker({"controller.kc=1.005"});
  EXPECT_GT(s.held, 100) << "the paper's tracker misses, and the loop holds through it";
  EXPECT_GT(s.late, 1.25 * s.early) << s.early << " " << s.late;
}

TEST(Ptz, WithThePapersTrackerAGainInsideTheSampledBoundDoesNotGrow) {
  // The twin: Kc = 0.96, inside. Its pole lies so near the unit circle (the motion's envelope would take 90 s to
  // fall by e) and the tracker's noise and held frames excite it so, that it keeps swinging over 30 s; it never grows.
  const Swings s = swings_with_the_papers_tracker({"controller.kc=0.96"});
  EXPECT_LT(s.late, 1.15 * s.early) << s.early << " " << s.late;
}

TEST(Ptz, StoppingTheDriveThroughEveryMissHidesTheDivergence) {
  // The other twin: no hold (hold_s 0), so a miss of more than the safety layer's 80 ms stops the drive, which on
  // the identified plant holds the camera where it is: the loop that runs is no longer the paper's, and the same
  // gain above the bound dies away.
  const Swings s = swings_with_the_papers_tracker({"controller.kc=1.005", "controller.hold_s=0"});
  EXPECT_GT(s.stopped, 50);
  EXPECT_LT(s.late, s.early) << s.early << " " << s.late;
}

// Share of frames with the nose in both cameras' images.
double in_both_views(const test::ScenarioTrace& tr) {
  int both = 0;
  for (size_t k = 0; k < tr.size(); ++k)
    both += !std::isnan(tr["left_truth_x"][k]) && !std::isnan(tr["right_truth_x"][k]);
  return static_cast<double>(both) / tr.size();
}

// ptz_person_50_best keeps the nose in both views on 95% of frames: its expect: list (the shipped suite runs it).
TEST(Ptz, WithoutControlTheWalkingPersonLeavesTheView) {
  // The twin of ptz_person_50_best's nose in both views on 95% of frames: the cameras hold still while the person
  // walks.
  // Whether the nose is in view is the ground truth's to say: no tracker needed, and no image either (loop_only: the
  // truth at 160x120, 40 s instead of 160 s).
  const auto tr = test::run_trace("ptz_person_50.yaml", with(loop_only, {"controller=none"}));
  EXPECT_LT(in_both_views(tr), 0.9);
}

// The face's height as a share of the image height, on frames with a face found, and its spread (max / min of the
// 10th and 90th percentiles).
std::pair<double, double> face_share(const test::ScenarioTrace& tr) {
  std::vector<double> h;
  for (size_t k = tr.at(4.0); k < tr.size(); ++k)
    if (tr["face_found"][k] > 0.5) h.push_back(tr["face_h"][k] / tr.scenario.cameras.height);
  std::sort(h.begin(), h.end());
  if (h.size() < 10) return {0.0, INFINITY};
  return {h[h.size() / 2], h[h.size() * 9 / 10] / h[h.size() / 10]};
}

// ptz_zoom_best holds the face's size (spread below 1.4) as shipped: its expect: list. Its twins here.
TEST(Ptz, AZoomThatIntegratesItsOwnCommandsRingsOnAFaceSeenOnEveryFrame) {
  // The twin of ptz_zoom_best's zoom_from_position: the zoom correcting from its last command.
  const auto tr = test::run_trace("ptz_zoom_best.yaml", {"controller.zoom_from_position=false"});
  EXPECT_GT(face_share(tr).second, 1.8);
}

TEST(Ptz, WithoutTheZoomHoldTheFacesSizeFollowsTheDistance) {
  // The twin of ptz_zoom_best's zoom hold: zoom left wide, the face's height changes with the distance (1.5 m to
  // 3.4 m: 2.3 times).
  const auto tr = test::run_trace("ptz_zoom_best.yaml", {"controller.zoom_hold=false"});
  EXPECT_GT(face_share(tr).second, 1.8);
}

}  // namespace
}  // namespace gazelab
