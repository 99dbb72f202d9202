#include "gazelab/control/script_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gazelab {

ScriptController::ScriptController(std::vector<ScriptStep> steps, std::vector<ScriptSine> sines,
                                   std::map<JointName, double> initial)
    : steps_(std::move(steps)), sines_(std::move(sines)), initial_(std::move(initial)) {
  std::stable_sort(steps_.begin(), steps_.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  auto add = [&](const JointName& r) {
    if (std::find(joints_.begin(), joints_.end(), r) == joints_.end()) joints_.push_back(r);
  };
  for (const auto& s : steps_) add(s.joint);
  for (const auto& s : sines_) add(s.joint);
  std::sort(joints_.begin(), joints_.end());
}

std::vector<JointName> ScriptController::required_joints() const { return joints_; }

double ScriptController::angle(const JointName& joint, double t) const {
  auto it = initial_.find(joint);
  double q = it == initial_.end() ? 0.0 : it->second;
  for (const auto& s : steps_)
    if (s.joint == joint && s.t <= t + 1e-9) q = s.angle;
  for (const auto& s : sines_)
    if (s.joint == joint && t >= s.start && t < s.stop)
      q += s.amplitude * std::sin(2.0 * std::numbers::pi * s.frequency * (t - s.start));
  return q;
}

std::vector<JointCommand> ScriptController::update(const Percept& input) {
  std::vector<JointCommand> out;
  for (const JointName& r : joints_) out.push_back({r, CommandMode::position, angle(r, input.t)});
  return out;
}

}  // namespace gazelab
