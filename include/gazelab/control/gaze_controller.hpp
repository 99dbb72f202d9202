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

// A learned inverse image Jacobian, for scoring against the simulator's: joint rates per pixel rate of a camera.
struct LearnedJacobian {
  size_t camera = 0;
  std::vector<JointName> joints;
  Eigen::MatrixXd C;  // joints x 2 (rad per pixel)
};

class GazeController {
 public:
  virtual ~GazeController() = default;
  virtual std::string name() const = 0;
  // The joints its commands name; the safety layer refuses a rig that does not map them.
  virtual std::vector<JointName> required_joints() const = 0;
  virtual std::vector<JointCommand> update(const Percept& input) = 0;
  // A gyro sample (rad/s, the gyro's frame) with the joints' encoders read at the same instant, at the gyro's own
  // rate between frames; commands are sent at once.
  virtual std::vector<JointCommand> on_gyro(double /*t*/, const Eigen::Vector3d& /*omega*/,
                                            const std::vector<JointState>& /*joints*/) {
    return {};
  }
  // Between frames, on every physics step while the simulated drives run (not through a serial board): commands
  // that renew the frame's, sent at once. None by default.
  virtual std::vector<JointCommand> between_frames(double /*t*/) { return {}; }
  // Named per-frame values for the log, fixed names, values after each update().
  virtual std::vector<std::string> diagnostic_names() const { return {}; }
  virtual std::vector<double> diagnostics() const { return {}; }
  // Each learned inverse image Jacobian, the dominant camera's first; none by default.
  virtual std::vector<LearnedJacobian> learned_jacobians() const { return {}; }
  // What it learned, as JSON text for the run folder's learned.json; empty when it learns nothing.
  virtual std::string learned_state() const { return {}; }
};

// Commands nothing: the head holds its initial pose.
class NoController : public GazeController {
 public:
  std::string name() const override { return "none"; }
  std::vector<JointName> required_joints() const override { return {}; }
  std::vector<JointCommand> update(const Percept&) override { return {}; }
};

}  // namespace gazelab
