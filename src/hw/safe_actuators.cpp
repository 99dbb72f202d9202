#include "gazelab/hw/safe_actuators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gazelab {
namespace {

bool contains(const std::vector<JointRole>& v, JointRole r) { return std::find(v.begin(), v.end(), r) != v.end(); }

}  // namespace

SafeActuators::SafeActuators(Actuators& backend, std::map<JointRole, JointLimits> limits,
                             const std::vector<JointRole>& head_roles, const std::vector<JointRole>& required,
                             std::function<double()> clock, SafetyOptions options,
                             std::optional<std::map<JointRole, double>> initial)
    : backend_(backend), clock_(std::move(clock)), options_(std::move(options)) {
  std::vector<JointRole> mapped;
  for (const auto& c : backend_.capabilities()) mapped.push_back(c.role);
  for (JointRole r : mapped)
    if (!contains(head_roles, r))
      throw std::invalid_argument("the rig maps joint " + std::string(role_name(r)) + ", which the head lacks");
  for (JointRole r : required)
    if (!contains(mapped, r))
      throw std::invalid_argument("the controller needs joint " + std::string(role_name(r)) +
                                  ", which the rig does not map");
  std::map<JointRole, double> start;
  if (initial) {
    start = *initial;
  } else {
    for (const auto& s : backend_.read()) start[s.role] = s.position;
  }
  for (JointRole r : mapped) {
    auto it = limits.find(r);
    if (it == limits.end()) throw std::invalid_argument("the URDF has no limits for joint " + std::string(role_name(r)));
    Joint j{r, it->second};
    const auto s = start.find(r);
    j.current = std::clamp(s == start.end() ? 0.0 : s->second, j.limits.lower, j.limits.upper);
    j.target = j.current;
    joints_.push_back(j);
  }
  last_write_ = last_tick_ = clock_();
}

std::vector<JointCapabilities> SafeActuators::capabilities() const {
  auto caps = backend_.capabilities();
  for (auto& c : caps)
    for (const auto& j : joints_)
      if (j.role == c.role) {
        c.min_position = std::max(c.min_position, j.limits.lower);
        c.max_position = std::min(c.max_position, j.limits.upper);
        c.max_velocity = c.max_velocity > 0 ? std::min(c.max_velocity, j.limits.velocity) : j.limits.velocity;
      }
  return caps;
}

void SafeActuators::write(const std::vector<JointCommand>& commands) {
  for (const auto& c : commands) {
    if (c.mode != CommandMode::position) throw std::invalid_argument("the safety layer passes position commands");
    if (!std::isfinite(c.value)) continue;  // never forward a NaN
    for (auto& j : joints_)
      if (j.role == c.role) j.target = std::clamp(c.value, j.limits.lower, j.limits.upper);
  }
  last_write_ = clock_();
  stopped_ = false;
  tick();
}

void SafeActuators::tick() {
  const double now = clock_();
  const double dt = std::max(0.0, now - last_tick_);
  last_tick_ = now;
  if (stopped_) return;
  if (now - last_write_ > options_.stale_after) {
    // Stale: hold where the joints are now and tell the backend to stop.
    for (auto& j : joints_) j.target = j.current;
    backend_.stop();
    stopped_ = true;
    return;
  }
  std::vector<JointCommand> out;
  for (auto& j : joints_) {
    const double step = j.limits.velocity * dt;
    j.current += std::clamp(j.target - j.current, -step, step);
    out.push_back({j.role, CommandMode::position, j.current});
  }
  backend_.write(out);
}

void SafeActuators::stop() {
  for (auto& j : joints_) j.target = j.current;
  backend_.stop();
  stopped_ = true;
}

void SafeActuators::rest() {
  std::vector<JointCommand> out;
  for (auto& j : joints_) {
    const auto it = options_.rest.find(j.role);
    j.current = j.target = std::clamp(it == options_.rest.end() ? 0.0 : it->second, j.limits.lower, j.limits.upper);
    out.push_back({j.role, CommandMode::position, j.current});
  }
  backend_.write(out);
}

double SafeActuators::sent(JointRole role) const {
  for (const auto& j : joints_)
    if (j.role == role) return j.current;
  throw std::invalid_argument("no joint " + std::string(role_name(role)));
}

}  // namespace gazelab
