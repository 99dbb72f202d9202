// The truth tracker: exact without noise, seeded noise of the requested size, and a delay in seconds.

#include <gtest/gtest.h>

#include <cmath>

#include "gazelab/vision/truth_tracker.hpp"

namespace gazelab {
namespace {

Frame frame_at(double t, double x) {
  Frame f;
  f.t = t;
  f.truth = GroundTruth{.pixel = {x, 50.0}, .in_view = true};
  return f;
}

TEST(TruthTracker, ReportsTruthExactly) {
  TruthTracker tracker({}, 1);
  const Target t = tracker.track(frame_at(0.0, 12.5));
  EXPECT_TRUE(t.valid);
  EXPECT_DOUBLE_EQ(t.pixel.x(), 12.5);
  Frame hidden = frame_at(0.1, 3.0);
  hidden.truth->in_view = false;
  EXPECT_FALSE(tracker.track(hidden).valid);
}

TEST(TruthTracker, NoiseHasTheRequestedSpread) {
  TruthTracker tracker({.noise_px = 2.0}, 3);
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double e = tracker.track(frame_at(i * 0.01, 80.0)).pixel.x() - 80.0;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.15);
  EXPECT_NEAR(std::sqrt(sum2 / n), 2.0, 0.1);
}

TEST(TruthTracker, DelayReturnsTheTruthOfAnOlderFrame) {
  TruthTracker tracker({.delay = 0.1}, 1);
  EXPECT_FALSE(tracker.track(frame_at(0.0, 0.0)).valid);  // nothing old enough yet
  for (int k = 1; k <= 10; ++k) {
    const Target t = tracker.track(frame_at(k * 0.05, k));
    if (k >= 2) {
      ASSERT_TRUE(t.valid);
      EXPECT_DOUBLE_EQ(t.pixel.x(), k - 2);
    }
  }
}

TEST(TruthTracker, RefusesFramesWithoutTruth) {
  TruthTracker tracker({}, 1);
  Frame f;
  EXPECT_THROW(tracker.track(f), std::runtime_error);
}

}  // namespace
}  // namespace gazelab
