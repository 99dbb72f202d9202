#include "gazelab/hw/urdf_limits.hpp"

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>

#include "gazelab/core/error.hpp"

namespace gazelab {

std::map<JointName, JointLimits> read_urdf_limits(const std::filesystem::path& urdf) {
  std::ifstream in(urdf);
  if (!in) throw ConfigError(urdf.string(), 0, "", "cannot read the URDF file");
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model) throw ConfigError(urdf.string(), 0, "", "urdfdom could not parse the file");
  std::map<JointName, JointLimits> out;
  for (const auto& [name, joint] : model->joints_) {
    if (joint->type == urdf::Joint::FIXED || joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR)
      continue;
    if (!joint->limits) throw ConfigError(urdf.string(), 0, name, "joint has no <limit>");
    out[name] = {joint->limits->lower, joint->limits->upper, joint->limits->velocity, joint->limits->effort};
  }
  return out;
}

std::vector<JointCapabilities> capabilities_of(const std::map<JointName, JointLimits>& limits) {
  std::vector<JointCapabilities> caps;
  for (const auto& [role, l] : limits)
    caps.push_back({.joint = role, .min_position = l.lower, .max_position = l.upper, .max_velocity = l.velocity});
  return caps;
}

}  // namespace gazelab
