#pragma once
// Centres the target in one camera with that camera's pan and tilt joints: the angular error off the optical axis
// (from the intrinsics) times a gain in 1/s, integrated into a position command or sent as a velocity. It works in
// radians and seconds, so it runs on any head with a pan and a tilt joint under a camera.

#include <optional>
#include <utility>

#include "gazelab/control/gaze_controller.hpp"

namespace gazelab {

struct CentringOptions {
  double gain = 6.0;           // 1/s: the angular error closed per second
  double dead_zone_deg = 0.0;  // errors smaller than this are left alone
  enum class Mode { position, velocity } mode = Mode::position;
};

class CentringController : public GazeController {
 public:
  using Range = std::pair<double, double>;  // rad
  // camera: index into the percept's cameras; pan, tilt: the joints, their initial angles and ranges.
  CentringController(CentringOptions options, size_t camera, JointName pan, JointName tilt, double pan0, double tilt0,
                     Range pan_range, Range tilt_range);
  std::string name() const override { return "centring"; }
  std::vector<JointName> required_joints() const override { return {pan_, tilt_}; }
  std::vector<JointCommand> update(const Percept& input) override;

 private:
  CentringOptions options_;
  size_t camera_;
  JointName pan_, tilt_;
  double pan_ref_, tilt_ref_;  // rad, the integrated position commands
  Range pan_range_, tilt_range_;
};

}  // namespace gazelab
