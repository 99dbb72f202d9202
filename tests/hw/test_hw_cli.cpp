// gazelab hw probe and jog against the emulated boards, and their errors.

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "gazelab/core/process.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

std::string rig(const std::string& name) { return (data_dir() / "rigs" / name).string(); }

// The emulated board's own line (what it decoded from the bytes, not what the host says it sent): joint -> text,
// "no command" or "9.990 deg" or "0.000 deg/s".
std::map<std::string, std::string> decoded(const std::string& output) {
  std::map<std::string, std::string> out;
  const auto at = output.find("the emulated board decoded:");
  if (at == std::string::npos) return out;
  std::istringstream line(output.substr(at + 27, output.find('\n', at) - at - 27));
  std::string item;
  while (std::getline(line, item, ';')) {
    std::istringstream words(item);
    std::string joint;
    words >> joint;
    std::string rest;
    std::getline(words, rest);
    if (!joint.empty()) out[joint] = rest.substr(rest.find_first_not_of(' '));
  }
  return out;
}
double decoded_deg(const std::map<std::string, std::string>& d, const std::string& joint) {
  const auto it = d.find(joint);
  return it == d.end() || it->second == "no command" ? std::nan("") : std::stod(it->second);
}

TEST(HwCli, ProbeOpensThePortAndMovesNothing) {
  auto p = test::run_gazelab("hw probe --rig " + rig("uc9_emulated.yaml"));
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.output.find("port open"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("one-way"), std::string::npos) << p.output;
  // Moves nothing, as the board saw it: not one of the nine servos got a command.
  const auto board = decoded(p.output);
  EXPECT_EQ(board.size(), 9u) << p.output;
  for (const auto& [joint, what] : board) EXPECT_EQ(what, "no command") << joint;

  const auto dir = test::scratch_dir("hwcli");
  std::ofstream(dir / "maestro.yaml")
      << "head: uc9\nactuators:\n  type: maestro\n  port: emulated\n  device: 12\n  joints:\n"
         "    neck_pan: {channel: 0}\n    left_eye_pan: {channel: 2, per_degree: 8}\n";
  p = test::run_gazelab("hw probe --rig " + (dir / "maestro.yaml").string());
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.output.find("errors: 0x0 (none)"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("left_eye_pan:"), std::string::npos) << p.output;
  // The Maestro answered Get Position and Get Errors, and took no Set Target.
  for (const auto& [joint, what] : decoded(p.output)) EXPECT_EQ(what, "no command") << joint;
  EXPECT_EQ(decoded(p.output).size(), 2u) << p.output;
}

TEST(HwCli, JogRampsOneJointAndClampsToTheUrdf) {
  auto p = test::run_gazelab("hw jog --rig " + rig("uc9_emulated.yaml") + " --joint left_eye_pan --deg 10");
  EXPECT_EQ(p.exit_code, 0) << p.output;
  // A Mini SSC cannot say where a servo stands: the move starts from the assumed 0 deg.
  EXPECT_NE(p.output.find("left_eye_pan: moving from 0 deg to 10 deg\n"), std::string::npos) << p.output;
  EXPECT_TRUE(std::regex_search(p.output, std::regex(R"(left_eye_pan: 10 deg after 0\.[0-9]+ s)"))) << p.output;
  // What the board decoded: the eye within half of its 0.37 deg tick of 10 deg, every other servo held where it
  // was assumed to stand (0 deg: a one-way board cannot say).
  auto board = decoded(p.output);
  EXPECT_NEAR(decoded_deg(board, "left_eye_pan"), 10.0, 0.37 / 2) << p.output;
  for (const auto& [joint, what] : board) {
    if (joint != "left_eye_pan") {
      EXPECT_EQ(decoded_deg(board, joint), 0.0) << joint << ": " << what;
    }
  }
  p = test::run_gazelab("hw jog --rig " + rig("uc9_emulated.yaml") + " --joint neck_tilt --deg 90");
  EXPECT_NE(p.output.find("neck_tilt: 20.1 deg (clamped to the URDF's limit)"), std::string::npos) << p.output;
  // Clamped on the wire: the board holds the last 0.17 deg tick inside the URDF's 20.1 deg.
  board = decoded(p.output);
  EXPECT_LE(decoded_deg(board, "neck_tilt"), 20.1 + 1e-3) << p.output;
  EXPECT_GT(decoded_deg(board, "neck_tilt"), 20.1 - 0.17) << p.output;
}

TEST(HwCli, ErrorsNameThePortTheFileOrTheJoint) {
  auto p = test::run_gazelab("hw probe --rig " + rig("uc9_minissc.yaml"));
  EXPECT_EQ(p.exit_code, 1) << p.output;
  EXPECT_NE(p.output.find("/dev/ttyUSB0"), std::string::npos) << p.output;
  p = test::run_gazelab("hw jog --rig " + rig("uc9_emulated.yaml") + " --joint tail --deg 3");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  const auto dir = test::scratch_dir("hwcli-bad");
  std::ofstream(dir / "bad.yaml")
      << "head: uc9\nactuators:\n  type: minissc\n  port: emulated\n  baud: 19200\n  joints:\n"
         "    neck_pan: {channel: 0}\n";
  p = test::run_gazelab("hw probe --rig " + (dir / "bad.yaml").string());
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find((dir / "bad.yaml").string() + ":5: actuators.baud:"), std::string::npos) << p.output;
}

TEST(HwCli, ProbeAndJogADynamixelBusInVelocityMode) {
  const std::string rig = std::string(GAZELAB_TEST_DATA) + "/dynamixel_dc_head.yaml";
  auto p = test::run_gazelab("hw probe --rig " + rig);
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.output.find("dynamixel on /dev/pts/"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("velocity mode, torque on, goal velocity 0"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("yaw: -92.1094 deg, 0 deg/s"), std::string::npos) << p.output;  // ID 3 at 2048, offset 1000
  // A velocity-mode joint is steered onto the angle by its encoder (the emulator integrates its rate).
  p = test::run_gazelab("hw jog --rig " + rig + " --joint yaw --deg -85");
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_TRUE(std::regex_search(p.output, std::regex(R"(yaw: -8[45](\.[0-9]+)? deg after [0-9.]+ s \(velocity mode)")))
      << p.output;
  // And left at rest on the bus: the servo's last Goal Velocity, as it decoded it, is 0.
  EXPECT_EQ(decoded(p.output)["yaw"], "0.000 deg/s") << p.output;
}

TEST(HwCli, AJogToNoAngleIsRefusedAtOnce) {
  // inf was clamped to the limit the layer then never reached (it drops non-finite targets): the jog never ended.
  for (const char* deg : {"inf", "nan", "1e308", "-inf"}) {
    const auto start = std::chrono::steady_clock::now();
    const auto p = test::run_gazelab("hw jog --rig " + rig("uc9_emulated.yaml") + " --joint left_eye_pan --deg " + deg);
    EXPECT_EQ(p.exit_code, 2) << deg << ": " << p.output;
    EXPECT_NE(p.output.find("--deg: expected an angle within +-360 degrees"), std::string::npos) << p.output;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  }
}

// A jog on its way, interrupted (SIGINT, then the same with SIGTERM): it returns within a second, exit 130, the
// joint stopped short of the target. The twin: the same jog left alone reaches its angle and exits 0.
TEST(HwCli, AnInterruptedJogStopsTheJointWithinASecond) {
  const std::string rig = std::string(GAZELAB_TEST_DATA) + "/dynamixel_dc_head.yaml";
  const auto dir = test::scratch_dir("jog-interrupt");
  auto jog = [&](int signal, const std::string& name) {
    const auto log = dir / name;
    const pid_t pid = spawn({.argv = {GAZELAB_BINARY, "hw", "jog", "--rig", rig, "--joint", "yaw", "--deg", "110"},
                             .env = {},
                             .output = log});
    // From -92 deg to 110 at 90 deg/s at most: over two seconds. Once it says it is moving (however long a loaded
    // machine takes to start it) and 0.3 s later, it is on its way.
    int status = -1;
    bool moving = false;
    for (int i = 0; i < 300 && !(moving = test::read_file(log).find("yaw: moving from") != std::string::npos); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_TRUE(moving) << "no 'yaw: moving from' within 15 s: " << test::read_file(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_FALSE(poll_exit(pid, status)) << "the jog ended before it could be interrupted";
    const auto sent = std::chrono::steady_clock::now();
    if (signal) kill(pid, signal);
    status = wait_for(pid);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    std::stringstream out;
    out << std::ifstream(log).rdbuf();
    return std::tuple{status, took, out.str()};
  };
  for (const int signal : {SIGINT, SIGTERM}) {
    const auto [status, took, out] = jog(signal, "interrupted-" + std::to_string(signal) + ".log");
    EXPECT_EQ(status, 130) << out;
    EXPECT_LT(took, 1.0) << out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(yaw: stopped at (-?[0-9.]+) deg \(interrupted\))"))) << out;
    EXPECT_LT(std::stod(m[1]), 100.0) << out;  // short of the target: it stopped where it was
  }
  const auto [status, took, out] = jog(0, "left-alone.log");
  EXPECT_EQ(status, 0) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(yaw: 1(09|10)(\.[0-9]+)? deg after)"))) << out;
}

}  // namespace
}  // namespace gazelab
