#include "gazelab/core/head.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gazelab {

const char* part_name(Part part) {
  switch (part) {
    case Part::neck:
      return "neck";
    case Part::camera:
      return "camera";
    case Part::eyes:
      return "eyes";
    case Part::other:
      return "other";
  }
  return "other";
}

const char* axis_name(Axis axis) {
  switch (axis) {
    case Axis::pan:
      return "pan";
    case Axis::tilt:
      return "tilt";
    case Axis::zoom:
      return "zoom";
    case Axis::roll:
      return "roll";
    case Axis::other:
      return "other";
  }
  return "other";
}

double CameraSpec::fovy_at_zoom(double z, int w, int h) const {
  const double magnification = std::pow(zoom_ratio, std::clamp(z, 0.0, 1.0));
  const double half_h = std::tan(0.5 * zoom_hfov_wide) / magnification;
  return 2.0 * std::atan(half_h * static_cast<double>(h) / static_cast<double>(w));
}

bool JointSpec::takes(CommandMode mode) const {
  return std::find(commands.begin(), commands.end(), mode) != commands.end();
}

std::string JointNeed::describe() const {
  const std::string a = std::string(axis_name(axis)) + (stepped ? " (stepped)" : "");
  switch (part) {
    case Part::neck:
      return "the neck " + a + " joint";
    case Part::eyes:
      return "the common eye " + a + " joint";
    case Part::other:
      return "an " + a + " joint";
    case Part::camera:
      break;
  }
  if (which == Which::dominant) return "the " + a + " joint of the dominant camera";
  if (which == Which::other) return "the " + a + " joint of a second camera";
  return "the " + a + " joint of camera " + camera;
}

const JointSpec* HeadSpec::joint(const JointName& n) const {
  for (const auto& j : joints)
    if (j.name == n) return &j;
  return nullptr;
}

std::string HeadSpec::joint_choices() const {
  std::string out = "its joints: ";
  for (const auto& j : joints) out += (&j == &joints.front() ? "" : ", ") + j.name;
  return out;
}

std::vector<JointName> HeadSpec::joint_names() const {
  std::vector<JointName> out;
  for (const auto& j : joints) out.push_back(j.name);
  return out;
}

size_t HeadSpec::dominant_index() const {
  if (cameras.empty()) throw std::logic_error("head " + name + " has no camera");
  for (size_t i = 0; i < cameras.size(); ++i)
    if (cameras[i].dominant) return i;
  return 0;
}

const CameraSpec& HeadSpec::dominant() const { return cameras[dominant_index()]; }

const CameraSpec* HeadSpec::camera(const std::string& n) const {
  for (const auto& c : cameras)
    if (c.name == n) return &c;
  return nullptr;
}

const SensorSpec* HeadSpec::sensor(const std::string& kind) const {
  for (const auto& s : sensors)
    if (s.kind == kind) return &s;
  return nullptr;
}

std::optional<JointName> HeadSpec::find(const JointNeed& need) const {
  if (need.part == Part::camera && cameras.empty()) return std::nullopt;
  auto fits = [&](const JointSpec& j) {
    return j.part == need.part && j.axis == need.axis && (!need.stepped || j.resolution > 0);
  };
  if (need.part == Part::camera) {
    for (const auto& j : joints)
      if (fits(j)) {
        const bool is_dominant = j.camera == dominant().name;
        if ((need.which == JointNeed::Which::dominant && is_dominant) ||
            (need.which == JointNeed::Which::other && !is_dominant) ||
            (need.which == JointNeed::Which::named && j.camera == need.camera))
          return j.name;
      }
    // No camera joint of its own on this axis: the joint that moves both eyes moves this camera too.
    JointNeed eyes = need;
    eyes.part = Part::eyes;
    return find(eyes);
  }
  for (const auto& j : joints)
    if (fits(j)) return j.name;
  return std::nullopt;
}

}  // namespace gazelab
