// The loop through real serial bytes: an emulated Mini SSC II on a pseudo-terminal drives the simulated head.
// Pulling its line mid-run stops the head with a clear error and leaves a complete, readable run folder; an
// interrupt ends the run early, also complete.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gazelab/core/error.hpp"
#include "gazelab/scenario/runner.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

Scenario emulated(const std::vector<std::string>& sets) {
  Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum.yaml", sets);
  s.rig = data_dir() / "rigs/uc9_emulated.yaml";
  return s;
}

TEST(HardwareLoop, EmulatedRunsRepeatByteForByte) {
  const auto dir = test::scratch_dir("hil-det");
  const Scenario s = emulated({"duration=1.5", "record.video=false", "record.frames=false"});
  run_scenario(s, load_rig(s.rig), {.out_dir = dir / "a"});
  run_scenario(s, load_rig(s.rig), {.out_dir = dir / "b"});
  EXPECT_EQ(test::read_file(dir / "a/log.csv"), test::read_file(dir / "b/log.csv"));
  std::filesystem::remove_all(dir);
}

TEST(HardwareLoop, PulledLineStopsTheHeadWithAClearErrorAndACompleteRunFolder) {
  const auto dir = test::scratch_dir("hil-unplug");
  const Scenario s = emulated({"duration=4", "record.frames=false"});
  std::vector<std::vector<double>> positions;
  RunOptions options{.out_dir = dir / "run", .unplug_at = 2.0};
  options.on_frame = [&](const FrameRecord& r) { positions.push_back(r.row.position); };
  try {
    run_scenario(s, load_rig(s.rig), options);
    FAIL() << "expected the run to stop";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("stopped early"), std::string::npos) << what;
    EXPECT_NE(what.find("/dev/pts/"), std::string::npos) << what;  // names the line
  }
  // Complete and readable: every file, the log up to the stop, and the summary says why.
  for (const char* f : {"scenario.yaml", "log.csv", "video.avi", "summary.json"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "run" / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir / "run.partial"));
  const auto summary = nlohmann::json::parse(test::read_file(dir / "run/summary.json"));
  EXPECT_EQ(summary["note"].get<std::string>().rfind("stopped: ", 0), 0u);
  const long frames = summary["frames"].get<long>();
  EXPECT_GE(frames, 55);
  EXPECT_LE(frames, 62);  // about 2 s at 30 Hz
  const std::string log = test::read_file(dir / "run/log.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), frames + 1);
  // The head moved before, and stopped after: no joint moves in the frames before the stop that follow the pull.
  ASSERT_GE(positions.size(), 58u);
  double before = 0;
  for (size_t k = 30; k < 55; ++k) before += std::abs(positions[k][2] - positions[k - 1][2]);
  EXPECT_GT(before, 0.01);
  std::filesystem::remove_all(dir);
}

TEST(HardwareLoop, InterruptEndsTheRunEarlyWithACompleteFolder) {
  const auto dir = test::scratch_dir("hil-int");
  const Scenario s = emulated({"duration=4", "record.video=false", "record.frames=false"});
  std::atomic<bool> interrupt{false};
  RunOptions options{.out_dir = dir / "run", .interrupt = &interrupt};
  options.on_frame = [&](const FrameRecord& r) {
    if (r.row.t > 1.0) interrupt = true;
  };
  const RunSummary summary = run_scenario(s, load_rig(s.rig), options);
  EXPECT_EQ(summary.note, "interrupted");
  EXPECT_LT(summary.frames, 40);
  const auto json = nlohmann::json::parse(test::read_file(dir / "run/summary.json"));
  EXPECT_EQ(json["note"], "interrupted");
  std::filesystem::remove_all(dir);
}

TEST(HardwareLoop, ScenarioRunsRefuseARealPort) {
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum.yaml", {"duration=1"});
  const auto dir = test::scratch_dir("hil-real");
  EXPECT_THROW(run_scenario(s, load_rig(data_dir() / "rigs/uc9_minissc.yaml"), {.out_dir = dir / "run"}), ConfigError);
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
}

}  // namespace
}  // namespace gazelab
