#pragma once
// The interface every gaze controller implements: a Percept (targets, joint states, ...) in, joint commands out.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/core/camera.hpp"
#include "gazelab/core/joint.hpp"

namespace gazelab {

// What the loop hands a controller each frame of the fastest camera.
struct Percept {
  double t = 0.0;                   // s
  double dt = 0.0;                  // s since the previous percept (one frame period on the first)
  std::vector<Target> targets;      // per camera, in the head's camera order (invalid: none this frame)
  std::vector<Intrinsics> cameras;  // the same order
  std::vector<JointState> joints;
  // Binocular disparity: where the dominant image's centre appears in the second image, minus the second
  // image's centre, in its pixels; none when no estimate this frame.
  std::optional<Eigen::Vector2d> disparity;
  std::optional<Eigen::Vector3d> point3d;  // a triangulated target, world metres
  std::optional<Eigen::Vector3d> gyro;     // rad/s, head frame
};

class GazeController {
 public:
  virtual ~GazeController() = default;
  virtual std::string name() const = 0;
  // The joints its commands name; the safety layer refuses a rig that does not map them.
  virtual std::vector<JointName> required_joints() const = 0;
  virtual std::vector<JointCommand> update(const Percept& input) = 0;
};

// Commands nothing: the head holds its initial pose.
class NoController : public GazeController {
 public:
  std::string name() const override { return "none"; }
  std::vector<JointName> required_joints() const override { return {}; }
  std::vector<JointCommand> update(const Percept&) override { return {}; }
};

}  // namespace gazelab
