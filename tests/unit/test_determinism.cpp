// Same scenario and seed, same bytes: two runs give an identical log.csv; another seed gives another.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "gazelab/control/script_controller.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/vision/truth_tracker.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

std::string run_log(const std::filesystem::path& out, std::uint64_t seed) {
  const Scenario s =
      load_scenario(std::string(GAZELAB_TEST_DATA) + "/short_pendulum.yaml", {"seed=" + std::to_string(seed)});
  run_scenario(s, load_rig(s.rig), {.out_dir = out});
  return test::read_file(out / "log.csv");
}

TEST(Determinism, SameSeedGivesByteIdenticalLog) {
  const auto dir = test::scratch_dir("determinism");
  const std::string a = run_log(dir / "a", 7);
  const std::string b = run_log(dir / "b", 7);
  const std::string c = run_log(dir / "c", 8);
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 1 + 45);  // header + 1.5 s at 30 Hz
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // the noisy truth tracker draws from the seed
  std::filesystem::remove_all(dir);
}

// The README's default as shipped (DI, partitioned control, vergence, video) with the frame archive on: the video and
// the PNGs are written on worker threads beside the loop, and the log repeats byte for byte all the same.
std::string default_log(const std::filesystem::path& out, const std::string& latency) {
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum.yaml",
                                   {"duration=2", "record.frames=true", "record.video=true", "latency=" + latency});
  run_scenario(s, load_rig(s.rig), {.out_dir = out});
  std::string bytes = test::read_file(out / "log.csv") + test::read_file(out / "frames/left_eye/index.json");
  for (const char* png : {"000000.png", "000030.png", "000059.png"})  // written on the archive's thread
    bytes += test::read_file(out / "frames/left_eye" / png);
  return bytes;
}

TEST(Determinism, WithItsWritersOffTheLoopTheDefaultRepeatsByteForByte) {
  const auto dir = test::scratch_dir("determinism-default");
  const std::string a = default_log(dir / "a", "0.02"), b = default_log(dir / "b", "0.02");
  ASSERT_GT(a.size(), 10000u);
  EXPECT_EQ(a, b);
  // The twin: the comparison sees a change in the loop (another processing latency, another log).
  EXPECT_NE(a, default_log(dir / "c", "0.03"));
  std::filesystem::remove_all(dir);
}

// The truth tracker reads no image: with no video, frame archive or observer looking either, the eyes are not
// rendered at all, and the log is the one the rendered run writes.
TEST(Rendering, AnImageNothingReadsIsNotRenderedAndTheLogIsTheSame) {
  const auto dir = test::scratch_dir("rendering");
  auto run = [&](const std::string& name, const std::string& video) {
    const Scenario s =
        load_scenario(std::string(GAZELAB_TEST_DATA) + "/short_pendulum.yaml", {"record.video=" + video});
    const RunSummary summary = run_scenario(s, load_rig(s.rig), {.out_dir = dir / name});
    return std::pair(test::read_file(dir / name / "log.csv"), summary.rendered_images);
  };
  const auto [blind_log, blind_renders] = run("blind", "false");
  const auto [seen_log, seen_renders] = run("seen", "true");
  EXPECT_EQ(blind_renders, 0);
  EXPECT_EQ(seen_renders, 2 * 45);  // the twin: the video reads both eyes at every one of the 45 frames
  ASSERT_GT(blind_log.size(), 1000u);
  EXPECT_EQ(blind_log, seen_log);
  std::filesystem::remove_all(dir);
}

// An image tracker on one eye and nothing on the other (no vergence): with no video only that eye is rendered, on
// its own, and the log is the one the run rendering both side by side writes.
TEST(Rendering, OneEyeRenderedAloneGivesTheLogOfBothRenderedTogether) {
  const auto dir = test::scratch_dir("rendering-one");
  auto run = [&](const std::string& name, const std::string& video) {
    const Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum.yaml",
                                     {"duration=1", "controller.binocular=none", "record.video=" + video});
    const RunSummary summary = run_scenario(s, load_rig(s.rig), {.out_dir = dir / name});
    return std::pair(test::read_file(dir / name / "log.csv"), summary.rendered_images);
  };
  const auto [one_log, one_renders] = run("one", "false");
  const auto [both_log, both_renders] = run("both", "true");
  EXPECT_EQ(one_renders, 30);
  EXPECT_EQ(both_renders, 60);  // the twin: the video reads both eyes
  ASSERT_GT(one_log.size(), 1000u);
  EXPECT_EQ(one_log, both_log);
  std::filesystem::remove_all(dir);
}

TEST(RunFolder, HoldsEveryFileAndRefusesToOverwrite) {
  const auto dir = test::scratch_dir("runfolder");
  const auto out = dir / "run";
  const auto p = test::run_gazelab("run " + std::string(GAZELAB_TEST_DATA) +
                                   "/short_pendulum.yaml --set record.video=true --out " + out.string());
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.output.find("run folder: " + out.string()), std::string::npos) << p.output;
  for (const char* f : {"scenario.yaml", "log.csv", "video.avi", "summary.json"})
    EXPECT_TRUE(std::filesystem::is_regular_file(out / f)) << f;
  EXPECT_GT(std::filesystem::file_size(out / "video.avi"), 10000u);
  const std::string summary = test::read_file(out / "summary.json");
  for (const char* key : {"\"sim_seconds\"", "\"wall_seconds\"", "\"frames\": 45", "\"real_time_factor\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key << " in " << summary;
  // The resolved scenario reloads to the same scenario.
  const Scenario again = load_scenario(out / "scenario.yaml");
  EXPECT_EQ(again.seed, 7u);
  EXPECT_DOUBLE_EQ(again.tracker.as<TruthTrackerOptions>().noise_px, 1.5);
  ASSERT_EQ(again.controller.as<ScriptOptions>().steps.size(), 1u);
  EXPECT_NEAR(again.controller.as<ScriptOptions>().steps[0].angle, 8.0 * M_PI / 180.0, 1e-9);
  // A second run into the same folder is refused and leaves the first one alone.
  const auto before = test::read_file(out / "log.csv");
  const auto q =
      test::run_gazelab("run " + std::string(GAZELAB_TEST_DATA) + "/short_pendulum.yaml --out " + out.string());
  EXPECT_EQ(q.exit_code, 2) << q.output;
  EXPECT_EQ(test::read_file(out / "log.csv"), before);
  std::filesystem::remove_all(dir);
}

// The PNG archive writes beside the loop, so a frame it cannot write may surface after the loop's last frame (in the
// writer's finish) or at a later frame's post: either way the run stops with the writer's error and keeps its folder.
TEST(RunFolder, AFrameThatCannotBeWrittenNearTheEndStopsTheRunAndKeepsWhatRan) {
  namespace fs = std::filesystem;
  const auto dir = test::scratch_dir("runfolder-late");
  const Scenario s = load_scenario(std::string(GAZELAB_TEST_DATA) + "/short_pendulum.yaml", {"record.frames=true"});
  auto run = [&](const std::string& name, bool spoil) -> std::string {
    const fs::path out = dir / name;
    RunOptions options{.out_dir = out};
    int seen = 0;
    options.on_frame = [&](const FrameRecord&) {
      // Three frames from the end (of 45) the left eye's folder becomes a file: its last PNGs cannot be written.
      if (!spoil || ++seen != 42) return;
      // (Moved aside at once, since the writer may be adding a PNG to it this moment.)
      const fs::path eye = fs::path(out.string() + ".partial") / "frames/left_eye";
      fs::rename(eye, dir / "left_eye_moved");
      std::ofstream(eye) << "not a folder\n";
    };
    try {
      run_scenario(s, load_rig(s.rig), options);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  const std::string error = run("spoiled", true);
  EXPECT_NE(error.find("the run stopped early (cannot write "), std::string::npos) << error;
  EXPECT_NE(error.find("left_eye/0000"), std::string::npos) << error;
  const fs::path kept = dir / "spoiled";
  ASSERT_TRUE(fs::is_regular_file(kept / "log.csv"));
  const std::string log = test::read_file(kept / "log.csv");
  EXPECT_GE(std::count(log.begin(), log.end(), '\n'), 40);  // the loop ran to frame 42 at least
  EXPECT_NE(test::read_file(kept / "summary.json").find("\"note\": \"stopped: cannot write "), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(kept / "frames/right_eye/index.json"));
  // The twin: the same run left alone writes every frame and says nothing.
  EXPECT_EQ(run("whole", false), "");
  EXPECT_TRUE(fs::is_regular_file(dir / "whole/frames/left_eye/index.json"));
  EXPECT_TRUE(fs::is_regular_file(dir / "whole/frames/left_eye/000044.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
