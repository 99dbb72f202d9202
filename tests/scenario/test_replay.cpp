// gazelab replay scores trackers on a run's recorded frames against its ground truth.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "gazelab/core/error.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/tools/replay.hpp"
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

// Issue 11's bar for the best preset, on its own recorded frames: DI's mean centre error at most 1 px and within
// 2 px on 90% of frames (lost frames count as misses), where OpenCV's CSRT holds 0.6-0.8 px.
::testing::AssertionResult meets_issue_11s_bar(const ReplayResult& di) {
  const auto& s = di.score;
  if (s.frames < 290u || s.mean > 1.0 || s.precision_2 < 0.9)
    return ::testing::AssertionFailure() << di.tracker << " on " << s.frames << " frames: mean " << s.mean
                                         << " px, within 2 px " << s.precision_2;
  return ::testing::AssertionSuccess() << "mean " << s.mean << " px, within 2 px " << s.precision_2;
}

// The run's own tracker settings with the sub-pixel read-out switched off (the twin), and with it the occlusion
// hold, which needs the read-out to find the merge: replay builds the run's tracker from its scenario.yaml.
void without_subpixel(const std::filesystem::path& run) {
  auto yaml = test::read_file(run / "scenario.yaml");
  const auto off = [&yaml](const std::string& key) {
    const std::string on = key + ": true";
    const auto at = yaml.find(on);
    if (at == std::string::npos) return false;
    yaml.replace(at, on.size(), key + ": false");
    return true;
  };
  ASSERT_TRUE(off("subpixel")) << "the run's tracker has no sub-pixel read-out to switch off";
  off("occlusion_hold");
  std::ofstream(run / "scenario.yaml") << yaml;
}

class ReplayBest : public ::testing::TestWithParam<const char*> {};

TEST_P(ReplayBest, TheSubpixelReadOutMeetsIssue11sBar) {
  const std::string name = GetParam();
  const auto dir = test::scratch_dir("replay-" + name);
  const Scenario s =
      load_scenario(data_dir() / ("scenarios/" + name + ".yaml"), {"record.frames=true", "record.video=false"});
  run_scenario(s, load_rig(s.rig), {.out_dir = dir / "run"});
  const ReplayResult with = replay(dir / "run", {"democratic"}).at(0);
  EXPECT_TRUE(meets_issue_11s_bar(with));
  // The twin: the same frames, read out at eq. 2's estimate (its centroid, no sub-pixel read-out). It sits where the
  // colour model, adapted from its ColorChecker prior, settled on the target, and where the face's cues peak: over
  // twice the read-out's mean error on both (the face 2.47 px against 0.53, the pendulum 0.64 against 0.21), and on
  // the face's frames it misses the bar. On the pendulum's it meets the bar too (0.92 within 2 px), since the
  // renewed eyes hold the ball near the image's centre (README).
  without_subpixel(dir / "run");
  const ReplayResult without = replay(dir / "run", {"democratic"}).at(0);
  EXPECT_GT(without.score.mean, 2.0 * with.score.mean);
  if (name == "uc9_face_best") {
    EXPECT_FALSE(meets_issue_11s_bar(without));
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Uc9, ReplayBest, ::testing::Values("uc9_pendulum_best", "uc9_face_best"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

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
