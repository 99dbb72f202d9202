// gazelab replay scores trackers on a run's recorded frames against its ground truth.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "gazelab/core/error.hpp"
#include "gazelab/scenario/replay.hpp"
#include "gazelab/scenario/runner.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

// truth, democratic, csrt, mil replayed on 4 s of the pendulum watched by a still head (120 frames): the truth
// scores perfectly against itself; DI bootstraps on the swing within a few frames and stays on the ball (5 px:
// the 10 px ball's radius); CSRT, started on the first true box, holds it; MIL within 10 px.
::testing::AssertionResult scored_on_the_ball(const std::vector<ReplayResult>& results) {
  if (results.size() != 4) return ::testing::AssertionFailure() << results.size() << " results";
  for (const auto& r : results)
    if (r.score.frames != 120u || r.ms_per_frame < 0.0)
      return ::testing::AssertionFailure() << r.tracker << ": " << r.score.frames << " frames";
  const auto& truth = results[0].score;
  if (truth.precision_2 != 1.0 || std::abs(truth.mean) > 1e-9)
    return ::testing::AssertionFailure() << "truth: mean " << truth.mean;
  const auto& di = results[1].score;
  if (di.lost > 3u || di.precision_5 < 0.95)
    return ::testing::AssertionFailure() << "democratic: lost " << di.lost << ", within 5 px " << di.precision_5;
  if (results[2].score.lost != 0u || results[2].score.precision_5 != 1.0)
    return ::testing::AssertionFailure() << "csrt: within 5 px " << results[2].score.precision_5;
  if (results[3].score.precision_10 <= 0.9)
    return ::testing::AssertionFailure() << "mil: within 10 px " << results[3].score.precision_10;
  return ::testing::AssertionSuccess();
}

TEST(Replay, ScoresDemocraticTruthAndOpenCvTrackersOnRecordedFrames) {
  const auto dir = test::scratch_dir("replay");
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum_watch.yaml",
                                   {"duration=4", "record.frames=true", "record.video=false"});
  run_scenario(s, load_rig(s.rig), {.out_dir = dir / "run"});
  EXPECT_TRUE(scored_on_the_ball(replay(dir / "run", {"truth", "democratic", "csrt", "mil"})));

  // The twin: the same frames with their recorded truth moved 20 px to the right. The scores follow the record:
  // DI, which finds the ball itself, is now 20 px off it, and the same check fails.
  std::filesystem::copy(dir / "run", dir / "moved", std::filesystem::copy_options::recursive);
  const auto index = dir / "moved/frames/left_eye/index.json";
  auto j = nlohmann::json::parse(test::read_file(index));
  for (auto& f : j["frames"]) f["truth"]["x"] = f["truth"]["x"].get<double>() + 20.0;
  std::ofstream(index) << j.dump();
  EXPECT_FALSE(scored_on_the_ball(replay(dir / "moved", {"truth", "democratic", "csrt", "mil"})));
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
