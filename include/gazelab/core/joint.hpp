#pragma once
// Joint roles (what controllers speak of) and the plain joint data that flows between controller and actuators.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gazelab {

// A head's joints are named by role in its MJCF and URDF; a rig maps roles to channels.
enum class JointRole {
  neck_pan,
  neck_tilt,
  left_eye_pan,
  left_eye_tilt,
  right_eye_pan,
  right_eye_tilt,
  jaw,
  eyebrow,
  smile,
};

inline constexpr JointRole kAllRoles[] = {
    JointRole::neck_pan,      JointRole::neck_tilt,      JointRole::left_eye_pan,
    JointRole::left_eye_tilt, JointRole::right_eye_pan,  JointRole::right_eye_tilt,
    JointRole::jaw,           JointRole::eyebrow,        JointRole::smile,
};

std::string_view role_name(JointRole role);
std::optional<JointRole> parse_role(std::string_view name);

// Measured state of one joint. Angles in radians, rates in rad/s.
struct JointState {
  JointRole role{};
  double position = 0.0;
  double velocity = 0.0;
};

enum class CommandMode { position, velocity };

// One command for one joint: a target angle (position mode) or a rate (velocity mode).
struct JointCommand {
  JointRole role{};
  CommandMode mode = CommandMode::position;
  double value = 0.0;
};

// What a backend can do with one joint; SafeActuators and controllers read it instead of guessing.
struct JointCapabilities {
  JointRole role{};
  double min_position = 0.0;  // rad
  double max_position = 0.0;  // rad
  double max_velocity = 0.0;  // rad/s
  double resolution = 0.0;    // rad per command step (servo tick); 0 = continuous
  bool position_mode = true;
  bool velocity_mode = false;
};

}  // namespace gazelab
