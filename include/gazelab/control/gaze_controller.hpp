#pragma once
// The interface every gaze controller implements: targets and joint states in, joint commands out.

#include <optional>
#include <string>
#include <vector>

#include "gazelab/core/camera.hpp"
#include "gazelab/core/joint.hpp"

namespace gazelab {

struct ControlInput {
  double t = 0.0;
  std::vector<Target> targets;      // per camera, in the order of the camera source
  std::vector<Intrinsics> cameras;  // the same order
  std::vector<JointState> joints;
  // Binocular disparity: where the left image's centre appears in the right image, minus the right image's
  // centre, in right-image pixels; none when no estimate this frame.
  std::optional<Eigen::Vector2d> disparity;
};

class GazeController {
 public:
  virtual ~GazeController() = default;
  virtual std::string name() const = 0;
  virtual std::vector<JointRole> required_roles() const = 0;
  virtual std::vector<JointCommand> update(const ControlInput& input) = 0;
};

// Commands nothing: the head holds its initial pose.
class NoController : public GazeController {
 public:
  std::string name() const override { return "none"; }
  std::vector<JointRole> required_roles() const override { return {}; }
  std::vector<JointCommand> update(const ControlInput&) override { return {}; }
};

}  // namespace gazelab
