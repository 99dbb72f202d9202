// gazelab replay scores trackers on a run's recorded frames against its ground truth.

#include <gtest/gtest.h>

#include "gazelab/core/error.hpp"
#include "gazelab/scenario/replay.hpp"
#include "gazelab/scenario/runner.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

TEST(Replay, ScoresDemocraticTruthAndOpenCvTrackersOnRecordedFrames) {
  const auto dir = test::scratch_dir("replay");
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum_watch.yaml",
                                   {"duration=4", "record.frames=true", "record.video=false"});
  run_scenario(s, load_rig(s.rig), {.out_dir = dir / "run"});
  const auto results = replay(dir / "run", {"truth", "democratic", "csrt", "mil"});
  ASSERT_EQ(results.size(), 4u);
  for (const auto& r : results) EXPECT_EQ(r.score.frames, 120u) << r.tracker;
  EXPECT_EQ(results[0].score.precision_2, 1.0);  // the truth scores perfectly against itself
  EXPECT_NEAR(results[0].score.mean, 0.0, 1e-9);
  // DI bootstraps on the swing within a few frames and stays on the ball.
  EXPECT_LE(results[1].score.lost, 3u);
  EXPECT_GE(results[1].score.precision_5, 0.95);
  // CSRT, started on the first true box, holds a rendered pendulum ball within 5 px of a still camera.
  EXPECT_EQ(results[2].score.lost, 0u);
  EXPECT_EQ(results[2].score.precision_5, 1.0);
  EXPECT_GT(results[3].score.precision_10, 0.9);
  for (const auto& r : results) EXPECT_GE(r.ms_per_frame, 0.0);
  std::filesystem::remove_all(dir);
}

TEST(Replay, RefusesRunsWithoutFramesAndUnknownTrackers) {
  const auto dir = test::scratch_dir("replay-bad");
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum_watch.yaml", {"duration=0.5"});
  run_scenario(s, load_rig(s.rig), {.out_dir = dir / "run"});
  EXPECT_THROW(replay(dir / "run", {"truth"}), ConfigError);
  const auto p = test::run_gazelab("replay " + (dir / "run").string() + " --tracker democratic");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("record.frames"), std::string::npos) << p.output;
  EXPECT_THROW(replay(dir / "run", {"meanshift"}), ConfigError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
