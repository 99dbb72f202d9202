// The Babybot head (models/heads/babybot/) and its parts, run through the shipped scenarios, judged on the
// simulator's ground truth: colour segmentation with the head still, the inverse image Jacobian learned from C = 0,
// the VOR against a turning torso and a stalled gyro, the same learning through an emulated Dynamixel bus, and the
// parts crossing heads (DI on the Babybot, the colour tracker on uc9). Each behaviour has its switched-off twin.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenario_trace.hpp"

namespace gazelab {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Share of the frames with the target in view whose estimate lies within max_deg of it (the dominant camera).
double share_within(const test::ScenarioTrace& tr, const std::string& prefix, double max_deg) {
  const auto& c = tr.scenario.cameras;
  const double f = 0.5 * c.height / std::tan(0.5 * tr.scenario.head.dominant().fovy);
  int in_view = 0, close = 0;
  for (size_t k = 0; k < tr.size(); ++k) {
    const double tx = tr[prefix + "_truth_x"][k], ty = tr[prefix + "_truth_y"][k];
    if (std::isnan(tx)) continue;
    ++in_view;
    const double ex = tr[prefix + "_est_x"][k], ey = tr[prefix + "_est_y"][k];
    if (!std::isnan(ex) && std::atan(std::hypot(ex - tx, ey - ty) / f) * kDeg <= max_deg) ++close;
  }
  return in_view ? static_cast<double>(close) / in_view : 0.0;
}

TEST(Babybot, TheColourTrackerHoldsThePassingToyWithTheHeadStill) {
  const auto tr = test::run_trace("babybot_segmentation.yaml");
  EXPECT_GE(share_within(tr, "left", 2.0), 0.9);
  // The object's histogram and the background's are told apart: the start condition's distance, at the end.
  EXPECT_GE(tr["colour_distance"].back(), 0.5);
  EXPECT_EQ(tr["colour_state"].back(), 1.0);
  // The log-polar camera's ground truth: the toy left of centre falls in the left half's sectors (16-47 of 64,
  // sector 0 at +x, counted towards +y), right of it in the others, and in outer rings when far off centre.
  for (size_t k = 0; k < tr.size(); ++k) {
    const double dx = tr["left_truth_x"][k] - 127.5, sector = tr["left_truth_sector"][k];
    if (std::abs(dx) < 40.0) continue;
    EXPECT_EQ(dx < 0, sector >= 16 && sector < 48) << "t = " << tr["t"][k];
    EXPECT_GE(tr["left_truth_ring"][k], 16.0);
  }
}

TEST(Babybot, WithTheHeadNeverStillTheColourTrackerNeverStarts) {
  // The twin: the torso turns from the start, so motion never bootstraps the object's histogram.
  const auto tr = test::run_trace(
      "babybot_segmentation.yaml",
      {"disturbance={joint: torso_yaw, sines: [{amplitude_deg: 5, freq_hz: 0.3, start: 0, stop: 100}]}"});
  EXPECT_LT(share_within(tr, "left", 2.0), 0.9);
  EXPECT_EQ(tr["colour_state"].back(), 0.0);
}

// The learned C's error against the simulator's inverse Jacobian once `steps` learning steps are done.
double error_after(const test::ScenarioTrace& tr, double steps) {
  for (size_t k = 0; k < tr.size(); ++k)
    if (tr["jacobian_samples"][k] >= steps && !std::isnan(tr["jacobian_error"][k])) return tr["jacobian_error"][k];
  return std::nan("");
}

TEST(Babybot, TheInverseJacobianIsLearnedFromZero) {
  // The paper's preset: J fitted from (Δq, Δs), C = J⁻¹, on the log-polar centroid: Fig. 8's "stable after about
  // ten steps, precise after about 200".
  const auto paper = test::run_trace("babybot_jacobian.yaml");
  EXPECT_LT(error_after(paper, 10), 0.3);
  EXPECT_LT(error_after(paper, 200), 0.1);
  // Past the paper (the Cartesian centroid): closer still.
  const auto best = test::run_trace("babybot_jacobian_best.yaml");
  EXPECT_LT(error_after(best, 10), 0.3);
  EXPECT_LT(error_after(best, 200), 0.05);
}

TEST(Babybot, TheInverseJacobianFittedTheOtherWayIsNotPrecise) {
  // The twin: C regressed on the tracker's noisy Δs (errors in variables) is shrunk towards 0.
  const auto paper = test::run_trace("babybot_jacobian.yaml", {"controller.rls.fit=inverse"});
  EXPECT_FALSE(error_after(paper, 200) < 0.1);
}

TEST(Babybot, WithoutExplorationNothingIsLearned) {
  // The twin: from C = 0 and no exploration the eyes never move, so no pair is ever taken and C stays 0.
  const auto tr = test::run_trace("babybot_jacobian_best.yaml", {"controller.exploration.sigma0_deg_s=0"});
  EXPECT_TRUE(std::isnan(error_after(tr, 200)));
  EXPECT_GE(tr["jacobian_error"].back(), 0.99);
}

TEST(Babybot, TheInverseJacobianIsLearnedThroughAnEmulatedDynamixelBus) {
  const auto tr = test::run_trace("babybot_jacobian_best.yaml", {}, "babybot_emulated.yaml");
  EXPECT_LT(error_after(tr, 10), 0.3);
  EXPECT_LT(error_after(tr, 200), 0.05);
}

// RMS of a column over [from, to), skipping nan.
double rms(const test::ScenarioTrace& tr, const std::string& column, double from, double to) {
  double sum = 0.0;
  int n = 0;
  for (size_t k = tr.at(from); k < tr.at(to); ++k)
    if (const double v = tr[column][k]; !std::isnan(v)) {
      sum += v * v;
      ++n;
    }
  return n ? std::sqrt(sum / n) : std::nan("");
}

// The VOR's gain over [from, to): minus the eye pan's rate against the head's yaw rate (gyro z), least squares.
double vor_gain(const test::ScenarioTrace& tr, double from, double to) {
  double num = 0.0, den = 0.0;
  for (size_t k = tr.at(from) + 1; k < tr.at(to); ++k) {
    const double eye = (tr["left_eye_pan_pos"][k] - tr["left_eye_pan_pos"][k - 1]) / (tr["t"][k] - tr["t"][k - 1]);
    const double head = tr["gyro_z"][k] * kDeg;
    num += -eye * head;
    den += head * head;
  }
  return num / den;
}

TEST(Babybot, TheVorCancelsTheTurningTorso) {
  // babybot_vor_best: the torso turns +-20 deg at 0.5 Hz from 12 s, the VOR acts from 22 s.
  const auto tr = test::run_trace("babybot_vor_best.yaml");
  const double off = rms(tr, "retinal_slip_deg_s", 13.0, 22.0), on = rms(tr, "retinal_slip_deg_s", 23.0, 32.0);
  EXPECT_GT(off, 20.0);  // the torso's peak rate is 63 deg/s: without the VOR the eyes lag far behind it
  EXPECT_LE(on, 0.2 * off);
  const double gain = vor_gain(tr, 23.0, 32.0);
  EXPECT_GE(gain, 0.9);
  EXPECT_LE(gain, 1.1);
}

TEST(Babybot, WithoutTheVorTheSlipStays) {
  const auto tr = test::run_trace("babybot_vor_best.yaml", {"controller.vor=false"});
  const double off = rms(tr, "retinal_slip_deg_s", 13.0, 22.0), on = rms(tr, "retinal_slip_deg_s", 23.0, 32.0);
  EXPECT_GT(on, 0.2 * off);
  EXPECT_LT(vor_gain(tr, 23.0, 32.0), 0.9);
}

// Gain learning (vor_options.learn_gain): the VOR starts at half the gain and adapts it from the slip it leaves, the
// image's rate through the learned C, while the torso turns with the VOR on (22-32 s). Over the last 4 s of it the
// eyes must counter-rotate at the 0.9-1.1 and leave at most 20% of the slip without the VOR, as with the set
// gain of 1 (TheVorCancelsTheTurningTorso); and the VOR must say it learned: its logged gain within 0.1 of 1.
::testing::AssertionResult learned_its_gain(const test::ScenarioTrace& tr) {
  const double off = rms(tr, "retinal_slip_deg_s", 13.0, 22.0), on = rms(tr, "retinal_slip_deg_s", 28.0, 32.0);
  const double gain = vor_gain(tr, 28.0, 32.0), logged = tr["vor_gain"][tr.at(32.0)];
  if (!(gain >= 0.9 && gain <= 1.1)) return ::testing::AssertionFailure() << "the eyes' gain " << gain;
  if (!(on <= 0.2 * off)) return ::testing::AssertionFailure() << "slip " << on << " deg/s against " << off;
  if (!(std::abs(logged - 1.0) <= 0.1)) return ::testing::AssertionFailure() << "the VOR's gain " << logged;
  return ::testing::AssertionSuccess();
}

const std::vector<std::string> kHalfGain = {"controller.vor_options.gain=0.5"};

TEST(Babybot, TheVorLearnsItsGainFromTheSlip) {
  std::vector<std::string> sets = kHalfGain;
  sets.push_back("controller.vor_options.learn_gain=true");
  EXPECT_TRUE(learned_its_gain(test::run_trace("babybot_vor_best.yaml", sets)));
}

// The twin: the same half gain, not learned.
TEST(Babybot, AHalfGainVorThatDoesNotLearnLeavesTheSlip) {
  EXPECT_FALSE(learned_its_gain(test::run_trace("babybot_vor_best.yaml", kHalfGain)));
}

// The largest gaze error (deg) over [from, to).
double worst_gaze(const test::ScenarioTrace& tr, double from, double to) {
  double worst = 0.0;
  for (size_t k = tr.at(from); k < tr.at(to); ++k)
    if (const double e = tr["left_gaze_err_deg"][k]; !std::isnan(e)) worst = std::max(worst, e);
  return worst;
}

TEST(Babybot, AStalledGyroLeavesTheEyesSteady) {
  // The gyro freezes at 26 s while the torso still turns: the best preset's VOR fades out, and the eyes go back to
  // the visual loop alone, no worse than without a VOR (12-22 s).
  const auto tr = test::run_trace("babybot_vor_best.yaml", {"gyro={stall_at: 26}"});
  const double without_vor = worst_gaze(tr, 13.0, 22.0);
  EXPECT_LE(worst_gaze(tr, 27.0, 32.0), 1.2 * without_vor);
  EXPECT_LT(tr["vor_weight"][tr.at(27.0)], 0.05);
}

TEST(Babybot, AVorThatTrustsAFrozenGyroDrivesTheEyesOff) {
  // The twin: the paper's VOR, with no stall detection, keeps counter-rotating at the frozen rate.
  const auto tr = test::run_trace("babybot_vor_best.yaml", {"gyro={stall_at: 26}", "controller.preset=paper"});
  EXPECT_GT(worst_gaze(tr, 27.0, 32.0), 1.2 * worst_gaze(tr, 13.0, 22.0));
}

// From the learned state (its C and saccade map), targets jumping within 15 deg every 1.5 s.
const std::vector<std::string> kLearnedJumps = {"controller.preset=best",
                                                "controller.load=models/heads/babybot/learned.json",
                                                "controller.learn_jacobian=false",
                                                "controller.learn_saccades=false",
                                                "stimulus.first_hold=2",
                                                "duration=45",
                                                "record.video=false"};

// Share of the trials (onsets after 3 s) whose gaze error (deg, ground truth) falls below 1 deg within `steps`
// frames of their onset: foveated.
double foveated_within(const test::ScenarioTrace& tr, size_t steps) {
  int trials = 0, foveated = 0;
  for (size_t k = 0; k + steps < tr.size(); ++k) {
    if (!(tr["saccade_onset"][k] > 0.5 && tr["t"][k] > 3.0)) continue;
    ++trials;
    bool hit = false;
    for (size_t j = 0; j <= steps; ++j) hit = hit || tr["left_gaze_err_deg"][k + j] < 1.0;
    foveated += hit;
  }
  return trials ? static_cast<double>(foveated) / trials : 0.0;
}

// 120 s of the learned state's jumps (about 75 trials): best aims each saccade again at every frame of it.
std::vector<std::string> learned_jumps_for_two_minutes() {
  auto sets = kLearnedJumps;
  for (auto& s : sets)
    if (s.rfind("duration=", 0) == 0) s = "duration=120";
  return sets;
}

TEST(Babybot, SaccadesAimedAgainFromEachFrameFoveateWithinThreeSteps) {
  const auto tr = test::run_trace("babybot_saccades.yaml", learned_jumps_for_two_minutes());
  EXPECT_GE(foveated_within(tr, 3), 0.9);
}

TEST(Babybot, SaccadesAimedOnceFromThePeripheryFoveateLessOften) {
  // The twin: each saccade aimed only from the onset's error, read where the log-polar cells are coarse.
  auto sets = learned_jumps_for_two_minutes();
  sets.push_back("controller.retarget_saccades=false");
  const auto tr = test::run_trace("babybot_saccades.yaml", sets);
  EXPECT_LT(foveated_within(tr, 3), 0.9);
}

// Share of the frames from t0 on whose gaze error (deg, the eye of that log prefix, ground truth) is below max_deg.
double gaze_within(const test::ScenarioTrace& tr, double t0, double max_deg, const std::string& eye = "left") {
  int n = 0, close = 0;
  for (size_t k = tr.at(t0); k < tr.size(); ++k) {
    ++n;
    close += tr[eye + "_gaze_err_deg"][k] < max_deg;
  }
  return n ? static_cast<double>(close) / n : 0.0;
}

TEST(Babybot, FromALearnedStateTheHeadFollowsAToyMovingIn3D) {
  // Everything on (best preset): the learned C and maps, saccades, neck, VOR, pursuit.
  const auto tr = test::run_trace("babybot_track_best.yaml");
  EXPECT_GE(gaze_within(tr, 2.0, 2.0, "left"), 0.9);
  EXPECT_GE(gaze_within(tr, 2.0, 2.0, "right"), 0.9);  // both eyes fixate: eq. 11's vergence is symmetric
  // The neck took part: it followed the eyes (eq. 11) by several degrees.
  double neck = 0.0;
  for (double q : tr["neck_pan_pos"]) neck = std::max(neck, std::abs(q));
  EXPECT_GT(neck, 3.0);
}

TEST(Babybot, FromALearnedStateThroughAnEmulatedDynamixelBus) {
  const auto tr = test::run_trace("babybot_track_best.yaml", {"duration=15"}, "babybot_emulated.yaml");
  EXPECT_GE(gaze_within(tr, 2.0, 2.0, "left"), 0.9);
  EXPECT_GE(gaze_within(tr, 2.0, 2.0, "right"), 0.9);
}

TEST(Babybot, WithoutALearnedStateTheHeadDoesNotFollow) {
  // The twin: the same run with C = 0 and no maps (nothing loaded, nothing learned).
  const auto tr = test::run_trace("babybot_track_best.yaml", {"controller.load=''"});
  EXPECT_LT(gaze_within(tr, 2.0, 2.0, "left"), 0.9);
  EXPECT_LT(gaze_within(tr, 2.0, 2.0, "right"), 0.9);
}

TEST(Babybot, DemocraticIntegrationTracksOnTheBabybot) {
  // DI (uc9's tracker) on the Babybot's cameras, the toy passing by: a tracker any head can use.
  const auto tr =
      test::run_trace("babybot_segmentation.yaml", {"tracker={type: democratic, width: 128, color: [230, 31, 26]}"});
  EXPECT_GE(share_within(tr, "left", 3.0), 0.8);
}

TEST(Babybot, TheColourTrackerTracksOnUc9) {
  // The Babybot's colour tracker on uc9's dominant eye, a red toy sweeping in front of the still head.
  const auto tr = test::run_trace("uc9_step.yaml", {"stimulus={type: toy, motion: sweep, amplitude_deg: 15, period: 4}",
                                                    "tracker={type: colour}", "controller={type: none}", "duration=8"});
  EXPECT_GE(share_within(tr, "left", 2.0), 0.9);
}

}  // namespace
}  // namespace gazelab
