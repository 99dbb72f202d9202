// Faults in sensing: a camera that freezes or stops delivering, a tracker whose estimate is not a number, a gyro
// sample off by a spike. The loop's guard holds the head while the data are bad, takes up tracking again after, and
// summary.json counts what was injected and what was found; each twin turns the guard off and shows what it is for.

#include <gtest/gtest.h>

#include <cmath>

#include "scenario_trace.hpp"

namespace gazelab {
namespace {

using test::ScenarioTrace;

// The widest swing of a column (deg) over [from, to).
double swing(const ScenarioTrace& tr, const std::string& column, double from, double to) {
  double lo = 1e300, hi = -1e300;
  for (size_t k = tr.at(from); k < tr.at(to); ++k) {
    lo = std::min(lo, tr[column][k]);
    hi = std::max(hi, tr[column][k]);
  }
  return hi - lo;
}

// The head's joints (their _pos columns) that move most over [from, to), and how far.
std::pair<std::string, double> most_moved(const ScenarioTrace& tr, double from, double to) {
  std::pair<std::string, double> out{"", 0.0};
  for (const auto& j : tr.scenario.head.joints)
    if (const double s = swing(tr, j.name + "_pos", from, to); s > out.second) out = {j.name, s};
  return out;
}

// Share of frames over [from, to) whose dominant estimate lies within px of the truth.
double within(const ScenarioTrace& tr, double px, double from, double to) {
  const std::string p = tr.scenario.head.dominant().log_prefix;
  int n = 0, close = 0;
  for (size_t k = tr.at(from); k < tr.at(to); ++k) {
    ++n;
    close += std::hypot(tr[p + "_est_x"][k] - tr[p + "_truth_x"][k], tr[p + "_est_y"][k] - tr[p + "_truth_y"][k]) <= px;
  }
  return n ? static_cast<double>(close) / n : 0.0;
}

ScenarioTrace pendulum(const std::string& fault, bool guard, nlohmann::json& summary) {
  return test::run_trace("uc9_pendulum.yaml",
                         {"duration=5", "record.video=false", "faults=[" + fault + "]",
                          std::string("sensing_guard=") + (guard ? "true" : "false")},
                         "", &summary);
}

TEST(SensingFaults, AFrozenCameraHoldsTheHeadAndTrackingGoesOnAfter) {
  nlohmann::json summary;
  const auto tr = pendulum("{fault: freeze, at: 2.0, seconds: 1.5}", true, summary);
  const auto& sensing = summary["sensing"];
  EXPECT_EQ(sensing["faults"][0]["what"], "freeze left_eye 1.5 s from 2 s");
  EXPECT_EQ(sensing["faults"][0]["frames_hit"], 45);
  EXPECT_EQ(sensing["detected"]["stale_frames"], 45);
  EXPECT_EQ(sensing["held_frames"], 45);
  // Held: once the last commands have gone stale (80 ms) nothing moves until the camera is back.
  const auto [joint, moved] = most_moved(tr, 2.2, 3.5);
  EXPECT_LT(moved, 0.01) << joint;
  // And tracking goes on: the last second as close as the second before the fault.
  EXPECT_GE(within(tr, 5.0, 4.0, 5.0), 0.9);
  EXPECT_GE(within(tr, 5.0, 1.0, 2.0), 0.9);
}

TEST(SensingFaultsTwin, WithoutTheGuardAFrozenCameraDrivesTheHeadAway) {
  nlohmann::json summary;
  const auto tr = pendulum("{fault: freeze, at: 2.0, seconds: 1.5}", false, summary);
  EXPECT_EQ(summary["sensing"]["detected"]["stale_frames"], 45);  // seen, and counted
  EXPECT_EQ(summary["sensing"]["held_frames"], 0);
  // The same error on every frame: the loop keeps turning the head after a target that does not move.
  EXPECT_GT(swing(tr, "neck_pan_pos", 2.2, 3.5), 5.0);
}

TEST(SensingFaults, ACameraThatStopsDeliveringHoldsTheHead) {
  nlohmann::json summary;
  const auto tr = pendulum("{fault: stop, at: 2.0, seconds: 0.5}", true, summary);
  EXPECT_EQ(summary["sensing"]["detected"]["missing_frames"], 15);
  EXPECT_EQ(summary["sensing"]["held_frames"], 15);
  const auto [joint, moved] = most_moved(tr, 2.2, 2.5);
  EXPECT_LT(moved, 0.01) << joint;
  EXPECT_GE(within(tr, 5.0, 4.0, 5.0), 0.9);
}

TEST(SensingFaults, AnEstimateThatIsNotANumberIsNoneAndControlGoesOn) {
  nlohmann::json summary;
  const auto tr = pendulum("{fault: nan, at: 2.0, seconds: 0.5}", true, summary);
  EXPECT_EQ(summary["sensing"]["detected"]["nan_estimates"], 15);
  EXPECT_EQ(summary["sensing"]["held_frames"], 15);
  // After it the commands are numbers again, and follow the pendulum.
  for (size_t k = tr.at(2.6); k < tr.size(); ++k) ASSERT_TRUE(std::isfinite(tr["left_eye_pan_cmd"][k])) << k;
  EXPECT_GT(swing(tr, "left_eye_pan_pos", 3.0, 5.0), 5.0);
}

TEST(SensingFaultsTwin, WithoutTheGuardOneNanPoisonsTheControllerForGood) {
  nlohmann::json summary;
  const auto tr = pendulum("{fault: nan, at: 2.0, seconds: 0.5}", false, summary);
  EXPECT_EQ(summary["sensing"]["detected"]["nan_estimates"], 15);
  // The safety layer refuses what is not a number, so the head does not move; but the controller's state is NaN
  // from then on and it never tracks again.
  EXPECT_TRUE(std::isnan(tr["left_eye_pan_cmd"].back()));
  EXPECT_LT(swing(tr, "left_eye_pan_pos", 3.0, 5.0), 0.01);
}

// The VOR (from 22 s) counter-rotates the eyes from the gyro: one sample 500 deg/s off at 23 s.
ScenarioTrace vor_spike(bool guard, nlohmann::json& summary) {
  return test::run_trace("babybot_vor_best.yaml",
                         {"duration=23.3", "record.video=false", "gyro.spike_at=23.0",
                          std::string("sensing_guard=") + (guard ? "true" : "false")},
                         "", &summary);
}

TEST(SensingFaults, AGyroSpikeIsReplacedByTheLastGoodSample) {
  nlohmann::json summary, twin_summary;
  const auto tr = vor_spike(true, summary);
  EXPECT_EQ(summary["sensing"]["gyro_spike"]["samples_hit"], 1);
  EXPECT_EQ(summary["sensing"]["detected"]["gyro_spikes"], 1);
  // What the loop used (logged at each frame; 23 s is a frame) never goes past the torso's own 63 deg/s.
  for (size_t k = tr.at(22.5); k < tr.size(); ++k) EXPECT_LT(std::abs(tr["gyro_z"][k]), deg2rad(70.0)) << tr["t"][k];
  // The twin: without the guard the spike is used, and the eye turns off its course.
  const auto twin = vor_spike(false, twin_summary);
  EXPECT_EQ(twin_summary["sensing"]["detected"]["gyro_spikes"], 1);
  EXPECT_GT(std::abs(twin["gyro_z"][twin.at(23.0)]), deg2rad(400.0));
  EXPECT_GT(std::abs(twin["right_eye_pan_pos"][twin.at(23.1)] - tr["right_eye_pan_pos"][tr.at(23.1)]), 0.1);
}

TEST(SensingFaults, AStalledOrSilentGyroIsCounted) {
  // A gyro with noise never reads the same twice: a frozen one repeats, a silent one misses its samples: at 200 Hz
  // from 23 s to the last frame (23.24 s at 25 Hz), 49 of them. The VOR's own fade answers both (test_babybot.cpp); the
  // guard says so.
  for (const char* stall : {"freeze", "drop"}) {
    nlohmann::json summary;
    test::run_trace("babybot_vor_best.yaml",
                    {"duration=23.3", "record.video=false", "record.frames=false", "gyro.stall_at=23.0",
                     std::string("gyro.stall=") + stall},
                    "", &summary);
    const auto& d = summary["sensing"]["detected"];
    const bool freeze = std::string(stall) == "freeze";
    EXPECT_NEAR(d[freeze ? "gyro_repeated_samples" : "gyro_missing_samples"].get<double>(), 49, 1) << stall;
    EXPECT_EQ(d[freeze ? "gyro_missing_samples" : "gyro_repeated_samples"], 0) << stall;
    EXPECT_EQ(d["gyro_spikes"], 0) << stall;
  }
}

TEST(SensingFaults, TheGuardFindsNoGlitchInAFullVorRun) {
  // Torso sines of 63 deg/s peak, its steps, the neck's saccades: all real motion, none taken for a spike.
  nlohmann::json summary;
  test::run_trace("babybot_vor_best.yaml", {"record.video=false"}, "", &summary);
  EXPECT_EQ(summary["sensing"]["detected"]["gyro_spikes"], 0);
  EXPECT_EQ(summary["sensing"]["held_frames"], 0);
}

}  // namespace
}  // namespace gazelab
