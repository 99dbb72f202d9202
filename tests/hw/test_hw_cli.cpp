// gazelab hw probe and jog against the emulated boards, and their errors.

#include <gtest/gtest.h>

#include <chrono>
#include <regex>

#include "test_support.hpp"

namespace gazelab {
namespace {

std::string rig(const std::string& name) { return (data_dir() / "rigs" / name).string(); }

TEST(HwCli, ProbeOpensThePortAndMovesNothing) {
  auto p = test::run_gazelab("hw probe --rig " + rig("uc9_emulated.yaml"));
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.output.find("port open"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("one-way"), std::string::npos) << p.output;

  const auto dir = test::scratch_dir("hwcli");
  std::ofstream(dir / "maestro.yaml")
      << "head: uc9\nactuators:\n  type: maestro\n  port: emulated\n  device: 12\n  joints:\n"
         "    neck_pan: {channel: 0}\n    left_eye_pan: {channel: 2, per_degree: 8}\n";
  p = test::run_gazelab("hw probe --rig " + (dir / "maestro.yaml").string());
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.output.find("errors: 0x0 (none)"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("left_eye_pan:"), std::string::npos) << p.output;
}

TEST(HwCli, JogRampsOneJointAndClampsToTheUrdf) {
  auto p = test::run_gazelab("hw jog --rig " + rig("uc9_emulated.yaml") + " --joint left_eye_pan --deg 10");
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_TRUE(std::regex_search(p.output, std::regex(R"(left_eye_pan: 10 deg after 0\.[0-9]+ s)"))) << p.output;
  p = test::run_gazelab("hw jog --rig " + rig("uc9_emulated.yaml") + " --joint neck_tilt --deg 90");
  EXPECT_NE(p.output.find("neck_tilt: 20.1 deg (clamped to the URDF's limit)"), std::string::npos) << p.output;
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

}  // namespace
}  // namespace gazelab
