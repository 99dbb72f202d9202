// The partitioned controller's renewals between frames (controller.renew, the best preset's): once a frame's command
// has reached the joints (its latency after the frame), each eye's command is advanced by the pursuit filter's rate
// for the time since, until 1.5 frames have passed without a new one; nothing before the latency has passed, and
// nothing with renew off.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/control/partitioned_controller.hpp"

namespace gazelab {
namespace {

constexpr double kRate = 0.5;  // rad/s: the target's direction turns at this rate
constexpr double kFrame = 1.0 / 30.0, kLatency = 0.02;

PartitionedOptions pursuit_options(bool renew) {
  PartitionedOptions o;
  o.predictive = true;
  o.binocular = PartitionedOptions::Binocular::both_eyes;
  o.neck = false;  // the eyes alone: their commands are the filter's aim
  o.tracking_width = 160;
  o.full_width = 160;
  o.lead_s = kLatency;
  o.pursuit_accel = 1.0;
  o.pursuit_noise_px = 0.05;
  o.renew = renew;
  o.latency = kLatency;
  o.frame_period = kFrame;
  return o;
}

struct Rig {
  PartitionedController::Joints joints{{{"eye_pan", "neck_pan", "right_pan"}, {"eye_tilt", "neck_tilt", "right_tilt"}}};
  std::vector<JointCapabilities> caps;
  Intrinsics K = Intrinsics::from_fovy(160, 120, 1.0);
  Rig() {
    for (const auto& axis : joints)
      for (const auto& j : axis)
        caps.push_back({.joint = j, .min_position = -1.0, .max_position = 1.0, .resolution = 1e-4});
  }
  // Frame k: the head held at zero, the target seen by both eyes kRate * t to the left of their axes.
  Percept frame(int k) const {
    const double t = k * kFrame;
    Target target;
    target.valid = true;
    target.pixel = {K.cx - K.fx * std::tan(kRate * t), K.cy};
    Percept p;
    p.t = t;
    p.dt = kFrame;
    p.targets = {target, target};
    p.cameras = {K, K};
    for (const auto& axis : joints)
      for (const auto& j : axis) p.joints.push_back({j, 0.0, 0.0});
    return p;
  }
};

double command_of(const std::vector<JointCommand>& commands, const JointName& joint) {
  for (const auto& c : commands)
    if (c.joint == joint) return c.value;
  return std::nan("");
}

TEST(PartitionedRenewals, EachEyeAdvancesAtTheFiltersRateOnceItsFramesCommandHasArrived) {
  const Rig rig;
  PartitionedController controller(pursuit_options(true), rig.caps, {}, rig.joints);
  std::vector<JointCommand> sent, before;
  const int last = 20;  // the filter has the rate by then
  for (int k = 0; k <= last; ++k) {
    before = sent;
    sent = controller.update(rig.frame(k));
    if (k < last) controller.between_frames(k * kFrame + kLatency);  // as the loop calls it on every step
  }
  const double t = last * kFrame, frame_command = command_of(sent, "eye_pan");
  // Before the latency has passed, the joints still hold the previous frame's command, advanced from its arrival.
  const auto early = controller.between_frames(t + 0.5 * kLatency);
  EXPECT_NEAR(command_of(early, "eye_pan"), command_of(before, "eye_pan") + kRate * (kFrame - 0.5 * kLatency), 2e-3);
  EXPECT_NEAR(command_of(before, "eye_pan"), frame_command - kRate * kFrame, 2e-3);
  // Once it has arrived: this frame's command, advanced at the target's rate for the time since.
  for (double since : {0.005, 0.015, 0.03}) {
    const auto renewed = controller.between_frames(t + kLatency + since);
    EXPECT_NEAR(command_of(renewed, "eye_pan"), frame_command + kRate * since, 2e-3) << since;
    EXPECT_NEAR(command_of(renewed, "right_pan"), command_of(sent, "right_pan") + kRate * since, 2e-3) << since;
    EXPECT_NEAR(command_of(renewed, "eye_tilt"), command_of(sent, "eye_tilt"), 2e-3) << since;  // it does not turn
    EXPECT_TRUE(std::isnan(command_of(renewed, "neck_pan")));  // renewals are the eyes' alone
  }
  // No new frame for 1.5 frame periods: the eyes hold where they were sent.
  EXPECT_TRUE(controller.between_frames(t + kLatency + 1.6 * kFrame).empty());
}

TEST(PartitionedRenewals, WithRenewOffNothingIsSentBetweenFrames) {
  const Rig rig;
  PartitionedController controller(pursuit_options(false), rig.caps, {}, rig.joints);
  for (int k = 0; k <= 20; ++k) controller.update(rig.frame(k));
  for (double since : {0.005, 0.015, 0.03})
    EXPECT_TRUE(controller.between_frames(20 * kFrame + kLatency + since).empty()) << since;
}

}  // namespace
}  // namespace gazelab
