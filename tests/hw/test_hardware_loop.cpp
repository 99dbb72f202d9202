// The loop through real serial bytes: an emulated Mini SSC II on a pseudo-terminal drives the simulated head.
// Pulling its line mid-run stops the head with a clear error and leaves a complete, readable run folder; an
// interrupt ends the run early, also complete. A Dynamixel bus and a chain of VISCA cameras, emulated, in the loop.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gazelab/core/error.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/loop/runner.hpp"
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
  // The head moved before the pull, and after it came to rest: the simulated head ran on half a second with what
  // the board last decoded (hobby servos hold their last pulse) and its fastest joint was then still. At rest is
  // below 1 deg/s: a 0.71 deg tick's servo settling at the end of a move is faster (tens of deg/s).
  ASSERT_GE(positions.size(), 58u);
  double before = 0;
  for (size_t k = 30; k < 55; ++k) before += std::abs(positions[k][2] - positions[k - 1][2]);
  EXPECT_GT(before, 0.01);
  ASSERT_TRUE(summary.contains("line")) << summary.dump();
  const double after = summary["line"]["after_stop"]["top_joint_speed_deg_s"].get<double>();
  EXPECT_LT(after, 1.0) << "the head still moves after the pull";
  EXPECT_EQ(summary["line"]["rest"].get<std::string>().rfind("not sent", 0), 0u) << "the line is gone";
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

TEST(HardwareLoop, SimulatedEyesCannotDriveARealBoard) {
  const auto dir = test::scratch_dir("hil-real");
  Rig rig = load_rig(data_dir() / "rigs/uc9_minissc.yaml");
  rig.cameras = CameraRig{};  // sim cameras with a real port: the board would move a head the eyes are not on
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum.yaml", {"duration=1"});
  EXPECT_THROW(run_scenario(s, rig, {.out_dir = dir / "run"}), ConfigError);
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  std::filesystem::remove_all(dir);
}

// 4 s of the pendulum watched by a still head, recorded; then the same head on the hardware loop: frames from the
// recording, commands to the emulated Mini SSC. What the loop's frames said: DI's estimates and the eye's command.
struct PlayedBack {
  RunSummary summary;
  std::vector<std::optional<Eigen::Vector2d>> estimates;
  std::vector<double> eye_commands;
  nlohmann::json truth;  // the simulator's, recorded with the frames
};
PlayedBack play_back(const std::string& name, const std::vector<std::string>& sets) {
  const auto dir = test::scratch_dir(name);
  const Scenario watch = load_scenario(data_dir() / "scenarios/uc9_pendulum_watch.yaml",
                                       {"duration=4", "record.frames=true", "record.video=false"});
  run_scenario(watch, load_rig(watch.rig), {.out_dir = dir / "sim"});
  Rig rig = load_rig(data_dir() / "rigs/uc9_emulated.yaml");
  rig.cameras.type = "video";
  rig.cameras.sources = {(dir / "sim/frames/left_eye/%06d.png").string(),
                         (dir / "sim/frames/right_eye/%06d.png").string()};
  auto all = sets;
  all.push_back("duration=60");
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_pendulum.yaml", all);
  PlayedBack out;
  RunOptions options{.out_dir = dir / "hw"};
  options.on_frame = [&](const FrameRecord& r) {
    out.estimates.push_back(r.row.estimate[0]);
    const auto at = std::find(r.roles.begin(), r.roles.end(), "left_eye_pan") - r.roles.begin();
    out.eye_commands.push_back(r.row.command[static_cast<size_t>(at)]);
  };
  out.summary = run_scenario(s, rig, options);
  out.truth = nlohmann::json::parse(test::read_file(dir / "sim/frames/left_eye/index.json"))["frames"];
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "hw/log.csv"));
  std::filesystem::remove_all(dir);
  return out;
}

// The recording ran out after its 120 frames; DI held the ball within 5 px (its radius) on 110 of them, scored
// against the recorded truth; and the controller drove the emulated eye through the safety layer over more than
// 0.05 rad (3 deg: the swing at the eye is about 20 deg), within the URDF's range.
::testing::AssertionResult drove_the_board(const PlayedBack& p) {
  if (p.summary.note != "the video ended") return ::testing::AssertionFailure() << "note: " << p.summary.note;
  if (p.estimates.size() != 120u) return ::testing::AssertionFailure() << p.estimates.size() << " frames";
  size_t close = 0;
  for (size_t k = 0; k < p.estimates.size(); ++k) {
    if (!p.estimates[k]) continue;
    const Eigen::Vector2d t(p.truth[k]["truth"]["x"].get<double>(), p.truth[k]["truth"]["y"].get<double>());
    close += (*p.estimates[k] - t).norm() <= 5.0;
  }
  if (close < 110u) return ::testing::AssertionFailure() << "within 5 px on " << close << " frames";
  const auto [lo, hi] = std::minmax_element(p.eye_commands.begin(), p.eye_commands.end());
  if (*hi - *lo <= 0.05) return ::testing::AssertionFailure() << "the eye was driven over " << *hi - *lo << " rad";
  if (*lo < -0.3735 - 1e-6 || *hi > 0.3735 + 1e-6)
    return ::testing::AssertionFailure() << "eye commands outside the range: " << *lo << " .. " << *hi;
  return ::testing::AssertionSuccess();
}

TEST(HardwareLoop, RecordedSimFramesPlayBackThroughTheTrackerToTheBoard) {
  EXPECT_TRUE(drove_the_board(play_back("hw-video", {})));
}

// The twin: the same frames and board with the controller off: the tracker still follows, the eye is not driven.
TEST(HardwareLoop, RecordedFramesWithNoControllerDriveNothing) {
  EXPECT_FALSE(drove_the_board(play_back("hw-video-off", {"controller=none"})));
}

// A velocity-mode Dynamixel bus, emulated, in the loop: the pan-tilt camera on DC velocity drives, the centring
// controller's rates sent as Sync Writes through the safety layer and decoded by the emulator to drive the simulated
// drives, the simulated encoders read back by Sync Read. It centres the step target as in simulation, and repeats
// byte for byte.
TEST(HardwareLoop, EmulatedDynamixelBusCentresAStepTargetAndRepeats) {
  const auto dir = test::scratch_dir("hil-dxl");
  test::dc_pantilt(dir);
  std::ofstream(dir / "rig.yaml") << "actuators:\n  type: dynamixel\n  port: emulated\n  baud: 1000000\n"
                                     "  update_period: 0.01\n  joints:\n    pan: {id: 1}\n"
                                     "    tilt: {id: 2, direction: -1, offset: 1000}\ncameras: sim\n";
  Scenario s = load_scenario(data_dir() / "scenarios/pantilt_step.yaml",
                             {"head=" + (dir / "head").string(), "controller.mode=velocity", "record.video=false"});
  s.rig = dir / "rig.yaml";
  std::vector<double> error_px;
  RunOptions options{.out_dir = dir / "a"};
  options.on_frame = [&](const FrameRecord& r) {
    error_px.push_back(r.row.truth[0] ? (*r.row.truth[0] - Eigen::Vector2d(159.5, 119.5)).norm() : 1e9);
  };
  run_scenario(s, load_rig(s.rig), options);
  ASSERT_GE(error_px.size(), 60u);
  EXPECT_GT(error_px[6], 70.0);  // 72 px off centre until the controller starts at 0.2 s
  double settled = 0;
  for (size_t k = error_px.size() - 8; k < error_px.size(); ++k) settled = std::max(settled, error_px[k]);
  EXPECT_LE(settled, 3.0);
  run_scenario(s, load_rig(s.rig), {.out_dir = dir / "b"});
  EXPECT_EQ(test::read_file(dir / "a/log.csv"), test::read_file(dir / "b/log.csv"));
  std::filesystem::remove_all(dir);
}

// The PTZ stereo rig's two VISCA cameras, emulated, in the loop (rigs/ptz_emulated.yaml): a scripted step for each
// of the head's joints goes through the safety layer as Pan-tilt Absolute and Zoom Direct packets on one 9600-baud
// line, the emulated chain decodes them into moves at a speed and zoom positions that drive the simulated cameras
// (VISCA camera models for pan and tilt), and the simulated positions come back as the chain's. Each camera ends
// where the script put it: left and right, up and down, each zoom at its own value.
TEST(HardwareLoop, EmulatedViscaCamerasMoveWhereTheCommandsSay) {
  const auto dir = test::scratch_dir("hil-visca");
  const HeadSpec& head = test::head("ptz_stereo");
  // Each joint's step from head.yaml's description of it (axis, camera), in joint units: rad, or the zoom's 0..1.
  std::map<JointName, double> target;
  std::ostringstream steps;
  for (const auto& j : head.joints) {
    const bool first = head.cameras.front().name == j.camera;
    const double value = j.axis == Axis::pan    ? deg2rad(first ? 8.0 : -12.0)
                         : j.axis == Axis::tilt ? deg2rad(first ? 6.0 : -4.0)
                                                : (first ? 0.5 : 0.25);
    target[j.name] = value;
    steps << "    - {joint: " << j.name << ", t: 0.2, deg: " << rad2deg(value) << "}\n";
  }
  std::ofstream(dir / "ptz.yaml") << "head: ptz_stereo\nactuator_override: {axes: [pan, tilt], model: visca}\n"
                                     "stimulus: {type: none}\ncameras: {width: 160, height: 120, fps: 25}\n"
                                     "physics: {timestep: 0.001}\nduration: 2.5\nseed: 1\ntracker: {type: truth}\n"
                                     "controller:\n  type: script\n  steps:\n"
                                  << steps.str() << "record: {video: false, frames: false}\n";
  Scenario s = load_scenario(dir / "ptz.yaml");
  s.rig = data_dir() / "rigs/ptz_emulated.yaml";
  std::vector<std::vector<double>> positions;
  std::vector<JointName> order;
  RunOptions options{.out_dir = dir / "run"};
  options.on_frame = [&](const FrameRecord& r) {
    positions.push_back(r.row.position);
    order = r.roles;
  };
  const RunSummary summary = run_scenario(s, load_rig(s.rig), options);
  EXPECT_EQ(summary.note, "");
  ASSERT_EQ(positions.size(), 62u);  // 2.5 s at 25 Hz
  ASSERT_EQ(order.size(), head.joints.size());
  for (size_t i = 0; i < order.size(); ++i) {
    SCOPED_TRACE(order[i]);
    const bool zoom = head.joint(order[i])->axis == Axis::zoom;
    EXPECT_NEAR(positions[3][i], 0.0, 1e-6);  // still at t = 0.12 s, before the steps
    // Pan and tilt within two counts (0.15 deg) of the target, the zoom within 0.5% of its range.
    EXPECT_NEAR(positions.back()[i], target[order[i]], zoom ? 0.005 : deg2rad(0.15));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
