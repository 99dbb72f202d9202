#pragma once
// The interface every actuator backend implements: the simulator's servos and, on hardware, serial boards.

#include <vector>

#include "gazelab/core/joint.hpp"

namespace gazelab {

class Actuators {
 public:
  virtual ~Actuators() = default;
  virtual std::vector<JointCapabilities> capabilities() const = 0;
  // Queue commands; a backend sends them at the rate its link allows.
  virtual void write(const std::vector<JointCommand>& commands) = 0;
  virtual std::vector<JointState> read() = 0;
  // Hold the present position and drop queued commands.
  virtual void stop() = 0;
};

}  // namespace gazelab
