// Each camera at its own rate: the loop runs at the fastest camera; a slower one renders (and its tracker runs) only
// when its frame is due, and holds its last image in between.

#include <gtest/gtest.h>

#include "scenario_trace.hpp"

namespace gazelab {
namespace {

// How many times a column's value changes from one frame to the next.
size_t changes(const std::vector<double>& v) {
  size_t n = 0;
  for (size_t k = 1; k < v.size(); ++k) n += v[k] != v[k - 1];
  return n;
}

TEST(CameraRates, ASlowerCameraRendersOnlyAtItsOwnRate) {
  const auto tr = test::run_trace("uc9_pendulum_watch.yaml",
                                  {"duration=1.5", "record.video=false", "cameras.rates={right_eye: 10}"});
  ASSERT_EQ(tr.size(), 45u);  // the loop at 30 Hz
  EXPECT_GE(changes(tr["left_truth_x"]), 40u);
  EXPECT_LE(changes(tr["right_truth_x"]), 15u);  // 10 Hz: a new image every third frame
  EXPECT_GE(changes(tr["right_truth_x"]), 12u);
}

TEST(CameraRates, WithoutRatesEveryCameraRendersEveryFrame) {
  const auto tr = test::run_trace("uc9_pendulum_watch.yaml", {"duration=1.5", "record.video=false"});
  EXPECT_GE(changes(tr["right_truth_x"]), 40u);
}

TEST(CameraRates, ARateAboveTheLoopsIsRefused) {
  const auto p = test::run_gazelab("check " + (data_dir() / "scenarios/uc9_pendulum_watch.yaml").string() +
                                   " --set 'cameras.rates={right_eye: 60}'");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("cameras.rates.right_eye: must be at most 30"), std::string::npos) << p.output;
}

}  // namespace
}  // namespace gazelab
