// The 9-DoF head tracks: Democratic Integration, the partitioned eye/neck controller and Gabor vergence, each
// held against the simulator's ground truth; and each check fails when the part it depends on is switched off.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "gazelab/sim/stimuli.hpp"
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

// The ball's angular radius from the head, at the step's distance (deg): a gaze error under it is on the ball.
double ball_radius_deg(const ScenarioTrace& tr) {
  const StimulusSpec spec = tr.scenario.stimulus_spec();
  return rad2deg(std::atan(Stimuli(spec, 1).target_radius() / spec.step.distance));
}

// The gaze error where the step response rests: its mean over the last 0.5 s (deg).
double resting_gaze_err(const ScenarioTrace& tr) {
  double sum = 0;
  const size_t from = tr.at(tr["t"].back() - 0.5);
  for (size_t k = from; k < tr.size(); ++k) sum += tr["left_gaze_err_deg"][k];
  return sum / static_cast<double>(tr.size() - from);
}

// Step response: settled index (first frame after which the gaze error stays within 1 deg of where it rests), or
// size() if it never does or rests off the ball. The band is about the resting error, not about zero: eq. 2's
// argmax (the paper preset) holds the resting ball on the edge of its colour plateau, about 3.7 px (2.4 deg) off its
// centre, the centroid about 1.5 px (1.3 deg; see WithTheBareArgmaxTheRestingBallIsHeldAtItsEdge).
size_t settled(const ScenarioTrace& tr, size_t from) {
  const double rest = resting_gaze_err(tr);
  if (!(rest < ball_radius_deg(tr))) return tr.size();
  size_t last_bad = from;
  bool any_bad = false;
  for (size_t k = from; k < tr.size(); ++k)
    if (!(std::abs(tr["left_gaze_err_deg"][k] - rest) <= 1.0)) {
      last_bad = k;
      any_bad = true;
    }
  return any_bad ? last_bad + 1 : from;
}

// The step's shape from switch-on (the ball 75 px right of the image centre, cx = 79.5): how far the visual error
// overshoots past where it comes to rest (px; its mean over the last 0.5 s), when the gaze settles (s after switch-on),
// the eye's pan at its peak, 0.2 s in and at the end, the neck's 0.2 s in and at the end (deg), the gaze error at the
// end (deg), and the frames after the eye's peak on which eye and neck turn in opposite directions (the paper's
// compensatory eye movement near the end of the move).
struct StepShape {
  double overshoot_px = 0, settle_s = INFINITY, eye_peak = 0, eye_early = 0, neck_early = 0, eye_end = 0, neck_end = 0,
         end_gaze_err_deg = INFINITY;
  int counter_frames = 0;
};

StepShape step_shape(const ScenarioTrace& tr) {
  StepShape s;
  const size_t on = tr.at(tr.scenario.controller_start), done = settled(tr, on),
               early = tr.at(tr.scenario.controller_start + 0.2);
  if (done < tr.size()) s.settle_s = tr["t"][done] - tr["t"][on];
  const size_t last = tr.at(tr["t"].back() - 0.5);
  double rest_x = 0;
  for (size_t k = last; k < tr.size(); ++k) rest_x += tr["left_truth_x"][k] / static_cast<double>(tr.size() - last);
  size_t peak = on;
  for (size_t k = on; k < tr.size(); ++k) {
    s.overshoot_px = std::max(s.overshoot_px, rest_x - tr["left_truth_x"][k]);
    if (std::abs(tr["left_eye_pan_pos"][k]) > s.eye_peak) s.eye_peak = std::abs(tr["left_eye_pan_pos"][k]), peak = k;
  }
  for (size_t k = peak + 1; k < tr.size(); ++k) {
    const double eye = tr["left_eye_pan_pos"][k] - tr["left_eye_pan_pos"][k - 1];
    const double neck = tr["neck_pan_pos"][k] - tr["neck_pan_pos"][k - 1];
    s.counter_frames += eye * neck < 0;
  }
  s.eye_early = std::abs(tr["left_eye_pan_pos"][early]);
  s.neck_early = std::abs(tr["neck_pan_pos"][early]);
  s.eye_end = tr["left_eye_pan_pos"].back();
  s.neck_end = tr["neck_pan_pos"].back();
  s.end_gaze_err_deg = tr["left_gaze_err_deg"].back();
  return s;
}

// What the paper's Fig. 6 left and its text show of any step: the eye moves first (within 0.2 s it has moved more
// than twice the neck), and far (over 10 deg); at the end the neck carries the gaze shift (80% of it) and the eye is
// back near centre (within 20% of its peak).
// Near the end the eye turns back against the neck, on at least 10 frames after its peak.
void expect_eye_first_then_neck(const StepShape& s) {
  EXPECT_GE(s.counter_frames, 10);
  EXPECT_GT(s.eye_early, 2.0 * s.neck_early);
  EXPECT_GT(s.eye_peak, 10.0);
  EXPECT_GE(std::abs(s.neck_end), 0.8 * std::abs(s.eye_end + s.neck_end));
  EXPECT_LE(std::abs(s.eye_end), 0.2 * s.eye_peak);
}

// The paper's controller (uc9_step: eq. 7 without the efference copy, Table 2's gains, eq. 2's argmax): "Near the
// end of the movement, the eye will move in the opposite direction of the neck movement ... There is an overshoot in
// the visual error at the end of the movement." Over 5 px past where the error comes to rest (7.9 px), the bound the
// paper tuned its eye gains to with the neck off, which the neck's own motion then carries the eye past; it ends on
// the ball (within its angular radius, 3.4 deg: the argmax rests 2.4 deg off its centre).
TEST(Uc9Step, ThePapersControllerOvershootsAtTheEndOfTheMove) {
  const ScenarioTrace tr = run_trace("uc9_step.yaml");
  const StepShape s = step_shape(tr);
  expect_eye_first_then_neck(s);
  EXPECT_GT(s.overshoot_px, 5.0);
  EXPECT_LT(s.end_gaze_err_deg, ball_radius_deg(tr));
  EXPECT_LT(s.settle_s, 4.0);  // 2.9 s
}

// The twin, the best preset's departure: the neck's efference copy counter-rotates the eyes by each neck command, so
// the neck's motion no longer carries the eye past the ball: at most 5 px of overshoot (issue 3's bound; 1.1 px),
// settled within 1.5 s (1.1 s).
TEST(Uc9Step, TheEfferenceCopyRemovesTheOvershoot) {
  const StepShape s = step_shape(run_trace("uc9_step.yaml", {"controller.neck_compensation=true"}));
  expect_eye_first_then_neck(s);
  EXPECT_LE(s.overshoot_px, 5.0);
  EXPECT_LE(s.settle_s, 1.5);
}

// Eq. 2's argmax, the paper preset's estimate, against the centroid of the result map's top (the best preset's
// departure): colour and shape give plateaus as wide as the ball, and the bare argmax lands on a plateau's edge
// wherever motion or prediction tip it. Over the last 2 s, the ball and the head at rest, the argmax's estimate stays
// on the ball but over 3 px off its centre (3.7 px on average; 10 px ball), the gaze ends over 2 deg off; the
// centroid's averages under 2.5 px (1.7 px).
double resting_error(const ScenarioTrace& tr) {
  double sum = 0;
  const size_t from = tr.at(tr["t"].back() - 2.0);
  for (size_t k = from; k < tr.size(); ++k) sum += centre_error(tr, k);
  return sum / static_cast<double>(tr.size() - from);
}

TEST(Uc9Step, WithTheBareArgmaxTheRestingBallIsHeldAtItsEdge) {
  const ScenarioTrace tr = run_trace("uc9_step.yaml");
  for (size_t k = tr.at(tr["t"].back() - 2.0); k < tr.size(); ++k) {
    ASSERT_GT(centre_error(tr, k), 3.0) << k;
    ASSERT_LT(centre_error(tr, k), 5.0) << k;  // on the ball (its 5 px radius), not lost (centre_error's 1e9)
  }
  EXPECT_GT(tr["left_gaze_err_deg"].back(), 2.0);
}

TEST(Uc9Step, TheCentroidHoldsTheRestingBallNearerItsCentre) {
  EXPECT_LT(resting_error(run_trace("uc9_step.yaml", {"tracker.estimate=centroid"})), 2.5);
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

// uc9_pendulum_best (issue 11): each eye on its own tracker and predictive pursuit, the commands renewed between
// frames and the neck at twice Table 2's K_P. From 3 s on, the share of frames on which the right eye looks within
// 1 deg of the ball (95.7%; the left eye 92.4%).
double right_eye_on_ball(const ScenarioTrace& tr) {
  const size_t from = tr.at(3.0);
  size_t on = 0;
  for (size_t k = from; k < tr.size(); ++k) on += tr["right_gaze_err_deg"][k] <= 1.0;
  return static_cast<double>(on) / static_cast<double>(tr.size() - from);
}

TEST(Uc9PendulumBest, TheRightEyeStaysWithinADegreeOfTheSwingingBall) {
  EXPECT_GE(right_eye_on_ball(run_trace("uc9_pendulum_best.yaml")), 0.9);
}

// The twins. Without renewals each eye steps once a frame, its step starting whenever the line's slot for it comes
// (0-22.5 ms at up to 79 deg/s; 86.7% at the best lead without them, 0.06 s). At Table 2's neck gain the neck takes
// too little of the swing and the right eye runs into its 19 deg limit at the swing's ends (80.0%).
TEST(Uc9PendulumBest, WithoutRenewalsTheRightEyeFallsBehindMoreOften) {
  EXPECT_LT(
      right_eye_on_ball(run_trace("uc9_pendulum_best.yaml", {"controller.renew=false", "controller.lead_s=0.06"})),
      0.9);
}

TEST(Uc9PendulumBest, AtTableTwosNeckGainTheRightEyeRunsIntoItsLimit) {
  const ScenarioTrace tr = run_trace("uc9_pendulum_best.yaml", {"controller.gains.neck_horizontal=[0.0189, 0.1]"});
  EXPECT_LT(right_eye_on_ball(tr), 0.9);
  const double limit = rad2deg(tr.scenario.head.joint("right_eye_pan")->upper);
  double widest = 0;
  for (double q : tr["right_eye_pan_pos"]) widest = std::max(widest, std::abs(q));
  EXPECT_GT(widest, limit - 1.0);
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

// Fig. 7: the motion cue (difference images) is suppressed "as soon as it becomes useless when the robot head starts
// to move". Its reliability falls from its initial 0.55 while the head is still too, as the other cues bootstrap
// and take their shares of the normalised qualities (eq. 4), so the head's part is shown against a control run with
// the head held still (the controller off, the same face and frames until switch-on):
// - at switch-on the cue still counts: its reliability exceeds the r0 (1 - alpha)^n that eq. 4 leaves a cue whose
//   quality was zero on every one of the n frames since the start (0.55 * 0.9^30 = 0.023 here);
// - within 1.5 s of switch-on (the neck starts 0.2 s after it) it falls below the least the head-still control
//   reaches in that time, and over the 1.5 s after that its mean stays below the least the control reaches in them
//   (on the paper preset it falls 0.7 s after switch-on, and averages 0.088 over those 1.5 s where the control
//   averages 0.113; after them, as the head slows towards the face's turn at 4 s, motion is a useful cue again and
//   earns more than in the control);
// - by their end colour and shape together hold more than their equal share of the four cues (2/4);
// - the head did move (neck over 1 deg by switch-on + 3 s), and the estimate stays on the face throughout (8 px).
::testing::AssertionResult motion_gives_way(const ScenarioTrace& tr, const ScenarioTrace& still) {
  const size_t on = tr.at(tr.scenario.controller_start), end = tr.at(tr.scenario.controller_start + 1.5);
  const double r0 = 0.55, alpha = 0.1;  // Sec. 5: the motion cue's initial reliability and alpha_rel
  const double useless = r0 * std::pow(1.0 - alpha, static_cast<double>(on));
  if (!(tr["rel_motion"][on] > useless))
    return ::testing::AssertionFailure() << "motion reliability " << tr["rel_motion"][on] << " at switch-on";
  const auto least = [&](size_t from, size_t to) {
    double floor = 1e9;
    for (size_t k = from; k < to; ++k) floor = std::min(floor, still["rel_motion"][k]);
    return floor;
  };
  const double floor = least(on, end);
  size_t fell = end;
  for (size_t k = on; k < end && fell == end; ++k)
    if (tr["rel_motion"][k] < floor) fell = k;
  if (fell == end)
    return ::testing::AssertionFailure() << "motion reliability stayed above the head-still run's " << floor;
  const size_t held = tr.at(tr["t"][fell] + 1.5);
  if (held >= tr.size()) return ::testing::AssertionFailure() << "the run ends within 1.5 s of the fall";
  const double after = least(fell, held);
  double mean = 0;
  for (size_t k = fell; k < held; ++k) mean += tr["rel_motion"][k] / static_cast<double>(held - fell);
  if (!(mean < after))
    return ::testing::AssertionFailure() << "motion reliability averages " << mean << " from " << tr["t"][fell]
                                         << " s, the head-still run's least " << after;
  if (!(tr["rel_color"][held] + tr["rel_shape"][held] > 0.5))
    return ::testing::AssertionFailure() << "colour and shape hold " << tr["rel_color"][held] + tr["rel_shape"][held];
  const double neck = std::abs(tr["neck_pan_pos"][tr.at(tr.scenario.controller_start + 3.0)]);
  if (!(neck > 1.0)) return ::testing::AssertionFailure() << "the head did not move: neck " << neck << " deg";
  if (share_within(tr, 0, 8.0) < 0.9)
    return ::testing::AssertionFailure() << "on the face on " << share_within(tr, 0, 8.0) << " of frames";
  return ::testing::AssertionSuccess();
}

TEST(Uc9Face, MotionCueGivesWayOnceTheHeadMovesAndTheFaceIsHeld) {
  EXPECT_TRUE(motion_gives_way(run_trace("uc9_face.yaml"), run_trace("uc9_face.yaml", {"controller=none"})));
}

// The twin: the same head movement and control run, with eq. 4's re-weighting switched off (alpha_rel 0: every cue
// keeps its initial reliability), so nothing suppresses the motion cue.
TEST(Uc9Face, WithoutReweightingTheMotionCueDoesNotGiveWay) {
  EXPECT_FALSE(motion_gives_way(run_trace("uc9_face.yaml", {"tracker.alpha_reliability=0"}),
                                run_trace("uc9_face.yaml", {"controller=none"})));
}

// A skin-coloured distractor crossing in front of the face from 3 s (the paper reports none in its scene): the paper
// preset holds the shipped photograph on 90% of frames within 8 px, and the head stays with it (the face, 0.3 m
// either side of the axis at 1 m, needs under 17 deg of neck), its colour model started at the ColorChecker's light
// skin (with the renderer's own skin colour, the distractor's material, as the prior it followed the distractor
// away: 72% of frames within 10 px, the neck turned 52 deg). The twin: with the shape and prediction cues off,
// colour and motion alone lose the face to the distractor.
double neck_turn(const ScenarioTrace& tr) {
  double most = 0;
  for (double q : tr["neck_pan_pos"]) most = std::max(most, std::abs(q));
  return most;
}

TEST(Uc9Face, ThePaperPresetHoldsTheFaceAsTheDistractorCrosses) {
  const ScenarioTrace tr = run_trace("uc9_face.yaml", {"distractor.enabled=true"});
  EXPECT_GE(share_within(tr, 0, 8.0), 0.9);
  EXPECT_LT(neck_turn(tr), 17.0);
}

TEST(Uc9Face, ColourAndMotionAloneLoseTheFaceToTheDistractor) {
  const ScenarioTrace tr =
      run_trace("uc9_face.yaml", {"distractor.enabled=true", "tracker.disable=[shape, prediction]"});
  EXPECT_LT(share_within(tr, 0, 8.0), 0.9);
}

// Vergence (Sec. 4.2, Fig. 5) aligns the right image's centre with the left image's centre: the right eye looks where
// the left eye looks, not at the ball itself. The bound on its gaze error, frame by frame, is the budget
//   left eye's gaze error + one tracking pixel (the disparity's resolution: 0.68 deg at f = 83.9 px)
//                         + half a tick of the right eye's pan servo (0.17 deg of its 0.33),
// the pixel and the tick read from the head and the scenario. It must hold within `frames` frames of switch-on and
// at the end; the left eye must fixate (1 deg) at switch-on and still hold the ball at the end, within its angular
// radius (4.8 deg at 0.4 m: eq. 2's argmax rests 5 px, 3.7 deg, off the ball's centre, on the edge of the colour
// model's plateau, which adapted from the ColorChecker prior by the paper's rule settles on the part of the ball
// nearest the prior's colour; see uc9_vergence.yaml), and the right one start off (5 deg).
::testing::AssertionResult right_eye_converges(const ScenarioTrace& tr, size_t frames) {
  const HeadSpec& head = tr.scenario.head;
  const CameraSpec* right = nullptr;
  for (const auto& c : head.cameras)
    if (!c.dominant) right = &c;
  if (!right) return ::testing::AssertionFailure() << "the head has no second camera";
  double tick = 0;
  for (const auto& j : head.joints)
    if (j.camera == right->name && j.axis == Axis::pan) tick = j.resolution;
  const double f = 0.5 * tr.scenario.cameras.height / std::tan(0.5 * right->fovy);
  const double slack = rad2deg(std::atan(1.0 / f)) + 0.5 * rad2deg(tick);
  const auto within = [&](size_t k) { return tr["right_gaze_err_deg"][k] <= tr["left_gaze_err_deg"][k] + slack; };
  const size_t on = tr.at(tr.scenario.controller_start);
  if (!(tr["left_gaze_err_deg"][on] < 1.0))
    return ::testing::AssertionFailure() << "the left eye does not fixate: " << tr["left_gaze_err_deg"][on];
  if (!(tr["right_gaze_err_deg"][on] > 5.0))
    return ::testing::AssertionFailure() << "the right eye starts on the ball: " << tr["right_gaze_err_deg"][on];
  size_t k = on;
  while (k <= on + frames && !within(k)) ++k;
  if (k > on + frames)
    return ::testing::AssertionFailure() << "right eye " << tr["right_gaze_err_deg"][on + frames] << " deg off after "
                                         << frames << " frames, budget "
                                         << tr["left_gaze_err_deg"][on + frames] + slack;
  if (!(tr["left_gaze_err_deg"].back() < ball_radius_deg(tr)))
    return ::testing::AssertionFailure() << "the left eye lost the ball: " << tr["left_gaze_err_deg"].back();
  if (!within(tr.size() - 1))
    return ::testing::AssertionFailure() << "right eye " << tr["right_gaze_err_deg"].back() << " deg off at the end";
  return ::testing::AssertionSuccess();
}

// Fig. 5 with Table 2's K_P = 0.075 (uc9_vergence, the paper preset): "it ... currently needs several frames to make
// the eyes converge": within 30 (1 s at 30 Hz), not within 10.
TEST(Uc9Vergence, WithTableTwosGainTheRightEyeConvergesInSeveralFrames) {
  const ScenarioTrace tr = run_trace("uc9_vergence.yaml");
  EXPECT_TRUE(right_eye_converges(tr, 30));
  EXPECT_FALSE(right_eye_converges(tr, 10));
}

// The twin: the same checks with the right eye conjugate with the left (vergence off).
TEST(Uc9Vergence, WithoutVergenceTheRightEyeStaysOff) {
  EXPECT_FALSE(right_eye_converges(run_trace("uc9_vergence.yaml", {"controller.binocular=none"}), 30));
}

// Past the paper: twice Table 2's K_P closes the vergence error (9 deg at the start) by 15% a frame, within 10 frames
// and without overshoot; Table 2's own gain does not make it in 10 (the test above).
TEST(Uc9Vergence, TwiceTheGainConvergesWithinTenFrames) {
  EXPECT_TRUE(right_eye_converges(run_trace("uc9_vergence.yaml", {"controller.gains.vergence=[0.15, 0.1]"}), 10));
}

// Issue 11's bar for the best preset on faces and light: while the distractor crosses, the estimate within 8 px of
// the face on 90% of the frames it is in view, on each face of the corpus (models/textures/faces/) and on the shipped
// photograph in four lightings (the photograph in the room's light: uc9_face_best's own expect).
// The share of the in-view frames within px, and whether the face is in view on at least half of the frames.
std::pair<double, bool> share_and_in_view(const ScenarioTrace& tr, double px) {
  size_t in_view = 0, ok = 0;
  for (size_t k = 0; k < tr.size(); ++k) {
    if (std::isnan(tr["left_truth_x"][k])) continue;
    ++in_view;
    ok += centre_error(tr, k) <= px;
  }
  return {in_view ? static_cast<double>(ok) / static_cast<double>(in_view) : 0.0, in_view >= tr.size() / 2};
}

double share_in_view_within(const ScenarioTrace& tr, double px) {
  const auto [share, in_view] = share_and_in_view(tr, px);
  if (!in_view) ADD_FAILURE() << "the face is out of view on over half of the " << tr.size() << " frames";
  return share;
}

struct FaceCase {
  const char* name;
  const char* set;  // the one key that makes the variant
};
void PrintTo(const FaceCase& c, std::ostream* os) { *os << c.name << ": " << c.set; }

class FacesAndLight : public ::testing::TestWithParam<FaceCase> {};

TEST_P(FacesAndLight, TheBestPresetHoldsTheFaceAsTheDistractorCrosses) {
  const ScenarioTrace tr = run_trace("uc9_face_best.yaml", {GetParam().set, "record.video=false"});
  EXPECT_GE(share_in_view_within(tr, 8.0), 0.9);
}

INSTANTIATE_TEST_SUITE_P(
    Uc9, FacesAndLight,
    ::testing::Values(FaceCase{"f1", "stimulus.image=models/textures/faces/f1_type1_adult_blond.png"},
                      FaceCase{"f2", "stimulus.image=models/textures/faces/f2_type2_old_grey_glasses.png"},
                      FaceCase{"f3", "stimulus.image=models/textures/faces/f3_type3_adult_black.png"},
                      FaceCase{"f4", "stimulus.image=models/textures/faces/f4_type4_adult_brown_glasses.png"},
                      FaceCase{"f5", "stimulus.image=models/textures/faces/f5_type5_child_black.png"},
                      FaceCase{"f6", "stimulus.image=models/textures/faces/f6_type6_old_grey.png"},
                      FaceCase{"f7", "stimulus.image=models/textures/faces/f7_type6_adult_bald_glasses.png"},
                      FaceCase{"f8", "stimulus.image=models/textures/faces/f8_type2_child_red.png"},
                      FaceCase{"dim", "lighting.intensity=0.5"}, FaceCase{"bright", "lighting.intensity=1.6"},
                      FaceCase{"cool", "lighting.colour=[0.8, 0.95, 1.2]"},
                      FaceCase{"side", "lighting.direction=[-0.4, -0.3, -1]"}),
    [](const auto& info) { return std::string(info.param.name); });

// The crossing, held at every lead from 0.03 to 0.07 s, not only at the shipped 0.06: the worst share of one
// variant (its one key) over the three leads. A face out of view on over half of the frames counts as not held (0).
double worst_over_leads(const std::string& variant, std::vector<std::string> set) {
  set.insert(set.end(), {variant, "record.video=false"});
  double worst = 1.0;
  for (const char* lead : {"0.03", "0.05", "0.07"}) {
    auto with_lead = set;
    with_lead.push_back(std::string("controller.lead_s=") + lead);
    const auto [share, in_view] = share_and_in_view(run_trace("uc9_face_best.yaml", with_lead), 8.0);
    worst = std::min(worst, in_view ? share : 0.0);
  }
  return worst;
}

const std::string kF6 = "stimulus.image=models/textures/faces/f6_type6_old_grey.png";
const std::string kBright = "lighting.intensity=1.6";

// With the prediction in the world and the occlusion hold, f6 (type VI skin, whose floor-brown match the head
// wanders to once it has lost the face) is held at every lead (0.99). Its twins lose it at one lead or more:
// without the hold the estimate rides the distractor and DI learns it (0.62 at 0.05 s); with the prediction in the
// image (eq. 14; the hold needs the world's directions, so it is off too) the eyes' own motion is fed back as the
// face's (0.71 at 0.03 s, 0.74 at 0.07 s; 0.89 at the shipped 0.06 s).
TEST(Uc9FaceBest, TheFaceIsHeldThroughTheCrossingAtEveryLead) { EXPECT_GE(worst_over_leads(kF6, {}), 0.9); }

TEST(Uc9FaceBest, WithoutTheOcclusionHoldTheDistractorTakesTheFaceAtSomeLead) {
  EXPECT_LT(worst_over_leads(kF6, {"tracker.occlusion_hold=false"}), 0.9);
}

TEST(Uc9FaceBest, WithThePredictionInTheImageTheFaceIsLostAtSomeLead) {
  EXPECT_LT(worst_over_leads(kF6, {"tracker.world_prediction=false", "tracker.occlusion_hold=false"}), 0.9);
}

// alpha_cue 0.02: with the hold every variant is held at the shipped lead at the paper's 0.05 too, but the slower
// models keep the crossing robust: the bright light is held at every lead (0.99), and at 0.05 it is lost at 0.05 s
// and 0.07 s (0.67, 0.63; README).
TEST(Uc9FaceBest, TheBrightLightIsHeldAtEveryLead) { EXPECT_GE(worst_over_leads(kBright, {}), 0.9); }

TEST(Uc9FaceBest, AtThePapersAlphaCueTheBrightLightIsLostAtSomeLead) {
  EXPECT_LT(worst_over_leads(kBright, {"tracker.alpha_cue=0.05"}), 0.9);
}

// brightness_width 255: the twin, the paper's brightness check (70 either side of the prior's Y), refuses f6's
// skin, which renders at Y 90, and the face is never held (0.04 of its in-view frames).
TEST(FacesAndLightTwin, WithThePapersBrightnessCheckTheDarkestSkinIsRefused) {
  const auto [share, in_view] = share_and_in_view(
      run_trace("uc9_face_best.yaml", {kF6, "record.video=false", "tracker.brightness_width=70"}), 8.0);
  EXPECT_LT(in_view ? share : 0.0, 0.9);
}

// The twin: on f1 with the paper's consecutive-frame motion cue (motion_interval 1), the best preset's other
// settings kept, DI does not hold the face (0.09 of the frames within 8 px; 0.98 with motion_interval 3).
TEST(FacesAndLightTwin, WithConsecutiveFrameMotionTheFlatFaceIsLost) {
  const ScenarioTrace tr =
      run_trace("uc9_face_best.yaml", {"stimulus.image=models/textures/faces/f1_type1_adult_blond.png",
                                       "record.video=false", "tracker.motion_interval=1"});
  EXPECT_LT(share_in_view_within(tr, 8.0), 0.9);
}

}  // namespace
}  // namespace gazelab
