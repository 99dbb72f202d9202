#pragma once
// Joint limits from a head's URDF (the hardware description), read with urdfdom.

#include <filesystem>
#include <map>
#include <vector>

#include "gazelab/core/joint.hpp"

namespace gazelab {

struct JointLimits {
  double lower = 0.0;     // rad
  double upper = 0.0;     // rad
  double velocity = 0.0;  // rad/s
  double effort = 0.0;    // N m
};

// Limits of every moving joint, by name; throws ConfigError for an unreadable file or a joint without limits.
std::map<JointName, JointLimits> read_urdf_limits(const std::filesystem::path& urdf);

// The same limits as backend capabilities (range and speed; the backend adds resolution and modes).
std::vector<JointCapabilities> capabilities_of(const std::map<JointName, JointLimits>& limits);

}  // namespace gazelab
