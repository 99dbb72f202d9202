// The 9-DoF head tracks: Democratic Integration, the partitioned eye/neck controller and Gabor vergence, each
// held against the simulator's ground truth; and each check fails when the part it depends on is switched off.

#include <gtest/gtest.h>

#include <cmath>

#include "scenario_trace.hpp"

namespace gazelab {
namespace {

using test::run_trace;
using test::ScenarioTrace;

double centre_error(const ScenarioTrace& tr, size_t k) {
  if (std::isnan(tr["left_est_x"][k])) return 1e9;  // lost counts as far off
  return std::hypot(tr["left_est_x"][k] - tr["left_truth_x"][k], tr["left_est_y"][k] - tr["left_truth_y"][k]);
}

double share_within(const ScenarioTrace& tr, size_t from, double px) {
  size_t ok = 0;
  for (size_t k = from; k < tr.size(); ++k) ok += centre_error(tr, k) <= px;
  return static_cast<double>(ok) / static_cast<double>(tr.size() - from);
}

// Step response: settled index (first frame after which the gaze error stays below 1.5 deg), or size() if never.
size_t settled(const ScenarioTrace& tr, size_t from) {
  size_t last_bad = from;
  bool any_bad = false;
  for (size_t k = from; k < tr.size(); ++k)
    if (!(tr["left_gaze_err_deg"][k] < 1.5)) {
      last_bad = k;
      any_bad = true;
    }
  return any_bad ? last_bad + 1 : from;
}

TEST(Uc9Step, EyeFirstThenNeckSettlesWithoutOvershoot) {
  const ScenarioTrace tr = run_trace("uc9_step.yaml");
  const size_t on = tr.at(tr.scenario.controller_start);
  const size_t done = settled(tr, on);
  ASSERT_LT(done, tr.size());
  EXPECT_LE(tr["t"][done] - tr["t"][on], 1.5) << "settled at " << tr["t"][done];
  // Overshoot of the visual error (the ball starts 75 px right of centre): at most 5 px past the centre.
  double overshoot = 0;
  const double cx = 79.5;
  for (size_t k = on; k < tr.size(); ++k) overshoot = std::max(overshoot, cx - tr["left_truth_x"][k]);
  EXPECT_LE(overshoot, 5.0);
  // The eye moves first: within 0.2 s of switch-on it has moved more than the neck.
  const size_t early = tr.at(tr.scenario.controller_start + 0.2);
  EXPECT_GT(std::abs(tr["left_eye_pan_pos"][early]), 2.0 * std::abs(tr["neck_pan_pos"][early]));
  // At the end the neck carries the gaze shift and the eye is back near centre.
  double eye_peak = 0;
  for (size_t k = on; k < tr.size(); ++k) eye_peak = std::max(eye_peak, std::abs(tr["left_eye_pan_pos"][k]));
  const double eye = tr["left_eye_pan_pos"].back(), neck = tr["neck_pan_pos"].back();
  EXPECT_GE(std::abs(neck), 0.8 * std::abs(eye + neck));
  EXPECT_LE(std::abs(eye), 0.2 * eye_peak);
  EXPECT_GT(eye_peak, 10.0);
}

TEST(Uc9Step, WithoutTheNeckTheEyeStaysDeviated) {
  const ScenarioTrace tr = run_trace("uc9_step.yaml", {"controller.neck=false"});
  double eye_peak = 0;
  for (double e : tr["left_eye_pan_pos"]) eye_peak = std::max(eye_peak, std::abs(e));
  EXPECT_LT(std::abs(tr["neck_pan_pos"].back()), 0.5);
  EXPECT_GT(std::abs(tr["left_eye_pan_pos"].back()), 0.2 * eye_peak);
}

TEST(Uc9Step, WithoutAControllerNothingSettles) {
  const ScenarioTrace tr = run_trace("uc9_step.yaml", {"controller=none"});
  EXPECT_EQ(settled(tr, tr.at(1.0)), tr.size());
}

// The pendulum checks, for the simulated servos and for hardware in the loop (the Mini SSC II protocol over a
// pseudo-terminal to its emulator, whose decoded positions drive the simulated head): DI holds the ball within
// 4 px (its 10 px diameter's radius, less a pixel) on 95% of frames, and the eye swings at the pendulum's
// frequency by more than 5 deg. Its gain, phase and retinal error are the scenario's expect: (test_pursuit.py).
::testing::AssertionResult pendulum_followed(const ScenarioTrace& tr) {
  const size_t from = tr.at(3.0);
  if (const double share = share_within(tr, from, 4.0); share < 0.95)
    return ::testing::AssertionFailure() << "held within 4 px on " << share << " of frames";
  for (size_t k = 0; k < tr.size(); ++k)
    if (std::isnan(tr["left_truth_x"][k])) return ::testing::AssertionFailure() << "out of view at " << tr["t"][k];
  // The eye's pan about its mean, crossed upwards: counted with a hysteresis of 1 deg (a still eye's numerical
  // noise crosses its mean at every other frame).
  const auto& eye = tr["left_eye_pan_pos"];
  double mean = 0;
  for (size_t k = from; k < tr.size(); ++k) mean += eye[k];
  mean /= static_cast<double>(tr.size() - from);
  constexpr double kHysteresis = 1.0;  // deg
  std::vector<double> ups;
  bool below = false;
  for (size_t k = from; k < tr.size(); ++k) {
    if (eye[k] < mean - kHysteresis) below = true;
    if (below && eye[k] > mean + kHysteresis) {
      ups.push_back(tr["t"][k]);
      below = false;
    }
  }
  if (ups.size() < 3) return ::testing::AssertionFailure() << ups.size() << " swings of the eye (3 expected in 7 s)";
  const double period = (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
  const double pendulum = 2.0 * M_PI * std::sqrt(1.0 / 9.81);  // 1 m
  if (std::abs(period - pendulum) > 0.1)
    return ::testing::AssertionFailure() << "the eye swings with period " << period << " s, not " << pendulum;
  double amplitude = 0;
  for (size_t k = from; k < tr.size(); ++k) amplitude = std::max(amplitude, std::abs(eye[k] - mean));
  if (amplitude <= 5.0) return ::testing::AssertionFailure() << "the eye swings by " << amplitude << " deg";
  return ::testing::AssertionSuccess();
}

TEST(Uc9Pendulum, TrackedWithinFourPixelsAndFollowedAtItsFrequency) {
  EXPECT_TRUE(pendulum_followed(run_trace("uc9_pendulum.yaml")));
}

TEST(Uc9Pendulum, SameChecksWithTheEmulatedMiniSscInTheLoop) {
  EXPECT_TRUE(pendulum_followed(run_trace("uc9_pendulum.yaml", {}, "uc9_emulated.yaml")));
}

// OpenCV's trackers in the closed loop, in DI's place (started on the first ground-truth box): CSRT passes the same
// checks as DI; with no controller (its twin) the eye never swings.
TEST(Uc9Pendulum, CsrtInTheLoopPassesTheSameChecks) {
  EXPECT_TRUE(pendulum_followed(run_trace("uc9_pendulum.yaml", {"tracker=csrt"})));
}

TEST(Uc9Pendulum, CsrtWithoutAControllerIsNotFollowed) {
  EXPECT_FALSE(pendulum_followed(run_trace("uc9_pendulum.yaml", {"tracker=csrt", "controller=none"})));
}

// MIL and KCF run the loop to its end (4 s here). MIL holds the ball within 8 px (its diameter less 2 px) from 1 s
// on, a coarser tracker than CSRT (its box moves in whole pixels of a sampled search). KCF loses a 10 px ball
// moving up to 4 px a frame for most frames, but says so: every estimate it does give is within 4 px of the truth.
TEST(Uc9Pendulum, MilAndKcfRunTheLoopToTheEnd) {
  const ScenarioTrace mil = run_trace("uc9_pendulum.yaml", {"tracker=mil", "duration=4"});
  ASSERT_EQ(mil.size(), 120u);
  EXPECT_GE(share_within(mil, mil.at(1.0), 8.0), 0.9);
  const ScenarioTrace kcf = run_trace("uc9_pendulum.yaml", {"tracker=kcf", "duration=4"});
  ASSERT_EQ(kcf.size(), 120u);
  size_t given = 0;
  for (size_t k = 0; k < kcf.size(); ++k) {
    if (std::isnan(kcf["left_est_x"][k])) continue;
    ++given;
    EXPECT_LE(centre_error(kcf, k), 4.0) << "at " << kcf["t"][k];
  }
  EXPECT_GE(given, 5u);
}

// Sec. 4.2's alternative: a tracker per eye, the right one sharing the left one's models, each eye on its own
// error and the neck on their mean. Both eyes then hold the ball alike: the right tracker within 4 px on 95% of
// frames, and the two eyes' gaze errors within 3 deg of each other on every frame. (A conjugate right eye misses
// the ball at 0.56 m by the vergence it lacks: 4.5 deg in the median over this run, up to the 6.6 deg the 65 mm
// baseline subtends there.)
::testing::AssertionResult both_eyes_hold(const ScenarioTrace& tr) {
  const size_t from = tr.at(3.0);
  size_t ok = 0, alike = 0;
  for (size_t k = from; k < tr.size(); ++k) {
    const double e =
        std::hypot(tr["right_est_x"][k] - tr["right_truth_x"][k], tr["right_est_y"][k] - tr["right_truth_y"][k]);
    ok += e <= 4.0;
    alike += std::abs(tr["right_gaze_err_deg"][k] - tr["left_gaze_err_deg"][k]) < 3.0;
  }
  const double n = static_cast<double>(tr.size() - from);
  if (ok / n < 0.95) return ::testing::AssertionFailure() << "right tracker within 4 px on " << ok / n;
  if (alike / n < 1.0) return ::testing::AssertionFailure() << "eyes alike within 3 deg on " << alike / n;
  if (share_within(tr, from, 4.0) < 0.95) return ::testing::AssertionFailure() << "left tracker lost the ball";
  return ::testing::AssertionSuccess();
}

TEST(Uc9Pendulum, TwoTrackersSharingModelsDriveEachEye) {
  EXPECT_TRUE(both_eyes_hold(run_trace("uc9_pendulum.yaml", {"controller.binocular=both_eyes", "tracker.eyes=both"})));
}

// The twin: the same two trackers, but the right eye conjugate with the left (each eye's own error switched off):
// the right tracker still sees the ball, the right eye does not look at it.
TEST(Uc9Pendulum, WithConjugateEyesTheRightEyeIsNotOnTheBall) {
  EXPECT_FALSE(both_eyes_hold(run_trace("uc9_pendulum.yaml", {"controller.binocular=none", "tracker.eyes=both"})));
}

// The twin of the emulated Mini SSC's checks: the same rig and checks with the controller off.
TEST(Uc9Pendulum, WithTheEmulatedMiniSscAndNoControllerTheEyeDoesNotFollow) {
  EXPECT_FALSE(pendulum_followed(run_trace("uc9_pendulum.yaml", {"controller=none"}, "uc9_emulated.yaml")));
}

// The twin: the same checks, the same 10 s, with the controller off: DI still holds the ball (it stays in view),
// but the eye does not swing.
TEST(Uc9Pendulum, WithoutAControllerTheEyeDoesNotFollow) {
  const ScenarioTrace tr = run_trace("uc9_pendulum.yaml", {"controller=none"});
  EXPECT_FALSE(pendulum_followed(tr));
  for (double e : tr["left_eye_pan_pos"]) ASSERT_LT(std::abs(e), 0.5);
}

TEST(Uc9Face, MotionCueGivesWayOnceTheHeadMovesAndTheFaceIsHeld) {
  const ScenarioTrace tr = run_trace("uc9_face.yaml");
  const size_t on = tr.at(tr.scenario.controller_start);
  // While the head is still, motion is a useful cue; once it moves, its reliability falls below 0.1 within 1 s
  // while colour and shape carry the estimate.
  EXPECT_GT(tr["rel_motion"][on], 0.1);
  size_t fell = tr.size();
  for (size_t k = on; k < tr.at(tr.scenario.controller_start + 1.0); ++k)
    if (tr["rel_motion"][k] < 0.1) {
      fell = k;
      break;
    }
  ASSERT_LT(fell, tr.size()) << "motion reliability did not fall below 0.1 within 1 s of the head moving";
  EXPECT_GT(tr["rel_color"][fell] + tr["rel_shape"][fell], 0.5);
  EXPECT_LE(centre_error(tr, fell), 8.0);
  EXPECT_GT(std::abs(tr["neck_pan_pos"][tr.at(tr.scenario.controller_start + 3.0)]), 1.0);  // the head did move
  // The estimate stays on the face while the distractor crosses in front of it.
  EXPECT_GE(share_within(tr, 0, 8.0), 0.9);
}

TEST(Uc9Face, ColourAndMotionAloneLoseTheFaceToTheDistractor) {
  const ScenarioTrace tr = run_trace("uc9_face.yaml", {"tracker.disable=[shape, prediction]"});
  EXPECT_LT(share_within(tr, 0, 8.0), 0.9);
}

TEST(Uc9Vergence, RightEyeConvergesWithinTenFramesOfLeftFixation) {
  const ScenarioTrace tr = run_trace("uc9_vergence.yaml");
  const size_t on = tr.at(tr.scenario.controller_start);
  ASSERT_LT(tr["left_gaze_err_deg"][on], 1.0);   // the left eye already fixates
  ASSERT_GT(tr["right_gaze_err_deg"][on], 5.0);  // the right one, parallel, does not
  double best = 1e9;
  for (size_t k = on; k <= on + 10; ++k) best = std::min(best, tr["right_gaze_err_deg"][k]);
  EXPECT_LT(best, 1.0);
  EXPECT_LT(tr["right_gaze_err_deg"].back(), 1.0);
}

TEST(Uc9Vergence, WithoutVergenceTheRightEyeStaysOff) {
  const ScenarioTrace tr = run_trace("uc9_vergence.yaml", {"controller.binocular=none"});
  EXPECT_GT(tr["right_gaze_err_deg"].back(), 5.0);
}

}  // namespace
}  // namespace gazelab
