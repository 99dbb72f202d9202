#pragma once
// The plain joint data that flows between controller and actuators; joints are named as the head's files name them.

#include <string>
#include <vector>

namespace gazelab {

// A joint is its name in the head's MJCF, URDF and description; a rig maps names to channels.
using JointName = std::string;

// Measured state of one joint. Angles in radians, rates in rad/s.
struct JointState {
  JointName joint;
  double position = 0.0;
  double velocity = 0.0;
};

// position: go to value (rad) as fast as allowed; velocity: turn at value (rad/s); position_speed: go to value at
// no more than speed (rad/s).
enum class CommandMode { position, velocity, position_speed };

const char* mode_name(CommandMode mode);

// One command for one joint.
struct JointCommand {
  JointName joint;
  CommandMode mode = CommandMode::position;
  double value = 0.0;
  double speed = 0.0;  // rad/s, position_speed only
};

// What a backend can do with one joint; SafeActuators and controllers read it instead of guessing.
struct JointCapabilities {
  JointName joint;
  double min_position = 0.0;  // rad
  double max_position = 0.0;  // rad
  double max_velocity = 0.0;  // rad/s
  double resolution = 0.0;    // rad per command step (servo tick); 0 = continuous
  bool position_mode = true;
  bool velocity_mode = false;
  bool speed_mode = false;  // position with speed
  bool accepts(CommandMode mode) const {
    return mode == CommandMode::position ? position_mode : mode == CommandMode::velocity ? velocity_mode : speed_mode;
  }
};

}  // namespace gazelab
