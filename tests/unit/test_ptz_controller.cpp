// The PTZ controller's hold through a tracker's miss (PtzOptions::hold_s): the paper's loop keeps u through a miss
// (a zero-order hold until the next measurement), so each camera's last pan and tilt command is sent again on every
// frame of a run of misses until it is hold_s old; past it, or with hold_s 0 (the twin), nothing is sent and the safety
// layer's watchdog stops the drive.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "gazelab/control/ptz_controller.hpp"

namespace gazelab {
namespace {

// Two parallel cameras 0.3 m apart looking along +z, that do not move (their poses ignore the joints).
PtzController make(double hold_s) {
  PtzOptions o;
  o.kc = 0.5;
  o.law = PtzOptions::Law::plant_input;
  o.hold_s = hold_s;
  std::vector<PtzController::Camera> cams(2);
  for (size_t i = 0; i < 2; ++i) {
    const std::string side = i == 0 ? "left" : "right";
    cams[i].index = i;
    cams[i].prefix = side;
    cams[i].pan = side + "_pan";
    cams[i].tilt = side + "_tilt";
  }
  CameraPose left, right;
  right.position.x() = 0.3;
  auto poses = [left, right](const std::vector<JointState>&) { return std::vector<CameraPose>{left, right}; };
  return PtzController(o, cams, poses, left, 1.0, PtzStability{});
}

// A frame at time t: both cameras see the target (a point 2 m ahead, 0.2 m to the left) or neither does.
Percept frame(double t, bool seen) {
  const Intrinsics K = Intrinsics::from_fovy(640, 480, 0.7);
  const Eigen::Vector3d p(-0.2, 0.0, 2.0);
  Percept in;
  in.t = t;
  in.dt = 0.04;
  in.cameras = {K, K};
  for (double base : {0.0, 0.3}) {
    const Eigen::Vector3d c = p - Eigen::Vector3d(base, 0, 0);
    in.targets.push_back({.valid = seen, .pixel = {K.cx + K.fx * c.x() / c.z(), K.cy + K.fy * c.y() / c.z()}});
  }
  for (const char* j : {"left_pan", "left_tilt", "right_pan", "right_tilt"}) in.joints.push_back({j, 0.0, 0.0});
  return in;
}

std::map<std::string, double> by_joint(const std::vector<JointCommand>& commands) {
  std::map<std::string, double> out;
  for (const auto& c : commands) out[c.joint] = c.value;
  return out;
}

double held_column(const PtzController& c, const std::string& camera) {
  const auto names = c.diagnostic_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == camera + "_held") return c.diagnostics()[i];
  return -1.0;
}

TEST(PtzHold, AMissSendsTheLastCommandAgainUntilTheHoldRunsOut) {
  PtzController c = make(0.1);
  const auto seen = by_joint(c.update(frame(0.0, true)));
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_GT(seen.at("left_pan"), 0.0);  // the target lies to the left: the pan turns left
  EXPECT_EQ(held_column(c, "left"), 0.0);
  // Misses at 0.04 and 0.08 s lie within the 0.1 s hold: the same four commands again.
  for (double t : {0.04, 0.08}) {
    EXPECT_EQ(by_joint(c.update(frame(t, false))), seen) << t;
    EXPECT_EQ(held_column(c, "left"), 1.0);
    EXPECT_EQ(held_column(c, "right"), 1.0);
  }
  // At 0.12 s the last command is 0.12 s old: nothing.
  EXPECT_TRUE(c.update(frame(0.12, false)).empty());
  EXPECT_TRUE(std::isnan(held_column(c, "left")));
  // Seen again: fresh commands, and a new miss holds for the whole hold_s again.
  EXPECT_EQ(by_joint(c.update(frame(0.16, true))).size(), 4u);
  EXPECT_EQ(c.update(frame(0.20, false)).size(), 4u);
}

TEST(PtzHold, WithoutTheHoldAMissSendsNothing) {
  PtzController c = make(0.0);
  EXPECT_EQ(c.update(frame(0.0, true)).size(), 4u);
  EXPECT_TRUE(c.update(frame(0.04, false)).empty());
  EXPECT_TRUE(std::isnan(held_column(c, "left")));
}

TEST(PtzHold, NothingIsHeldBeforeTheFirstCommand) {
  PtzController c = make(10.0);
  EXPECT_TRUE(c.update(frame(0.0, false)).empty());
}

}  // namespace
}  // namespace gazelab
