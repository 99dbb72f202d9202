#include "gazelab/hw/safe_actuators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gazelab {
namespace {

bool contains(const std::vector<JointName>& v, const JointName& r) {
  return std::find(v.begin(), v.end(), r) != v.end();
}

}  // namespace

SafeActuators::SafeActuators(Actuators& backend, std::map<JointName, JointLimits> limits,
                             const std::vector<JointName>& head_joints, const std::vector<JointName>& required,
                             std::function<double()> clock, SafetyOptions options,
                             std::optional<std::map<JointName, double>> initial)
    : backend_(backend), clock_(std::move(clock)), options_(std::move(options)) {
  const auto caps = backend_.capabilities();
  std::vector<JointName> mapped;
  for (const auto& c : caps) mapped.push_back(c.joint);
  for (const JointName& r : mapped)
    if (!contains(head_joints, r)) throw std::invalid_argument("the rig maps joint " + r + ", which the head lacks");
  for (const JointName& r : required)
    if (!contains(mapped, r))
      throw std::invalid_argument("the controller needs joint " + r + ", which the rig does not map");
  std::map<JointName, double> start;
  if (initial) {
    start = *initial;
  } else {
    for (const auto& s : backend_.read()) start[s.joint] = s.position;
  }
  for (const auto& c : caps) {
    auto it = limits.find(c.joint);
    if (it == limits.end()) throw std::invalid_argument("the URDF has no limits for joint " + c.joint);
    Joint j{.name = c.joint, .limits = it->second, .caps = c};
    j.mode = c.position_mode ? CommandMode::position : CommandMode::velocity;
    const auto s = start.find(c.joint);
    j.current = std::clamp(s == start.end() ? 0.0 : s->second, j.limits.lower, j.limits.upper);
    j.target = j.current;
    j.speed = j.limits.velocity;
    joints_.push_back(j);
  }
  last_write_ = last_tick_ = clock_();
}

SafeActuators::Joint& SafeActuators::joint(const JointName& name) {
  for (auto& j : joints_)
    if (j.name == name) return j;
  throw std::invalid_argument("no joint " + name);
}

std::vector<JointCapabilities> SafeActuators::capabilities() const {
  auto caps = backend_.capabilities();
  for (auto& c : caps)
    for (const auto& j : joints_)
      if (j.name == c.joint) {
        c.min_position = std::max(c.min_position, j.limits.lower);
        c.max_position = std::min(c.max_position, j.limits.upper);
        c.max_velocity = c.max_velocity > 0 ? std::min(c.max_velocity, j.limits.velocity) : j.limits.velocity;
        // The layer ramps positions itself, so any position joint takes a speed.
        c.speed_mode = c.speed_mode || c.position_mode;
      }
  return caps;
}

void SafeActuators::write(const std::vector<JointCommand>& commands) {
  bool accepted = false;  // only a command that is used keeps the watchdog quiet
  for (const auto& c : commands) {
    if (!std::isfinite(c.value) || (c.mode == CommandMode::position_speed && !std::isfinite(c.speed)))
      continue;  // never forward a NaN
    for (auto& j : joints_) {
      if (j.name != c.joint) continue;
      const bool position_like = c.mode != CommandMode::velocity;
      if (position_like ? !j.caps.position_mode : !j.caps.velocity_mode)
        throw std::invalid_argument("joint " + j.name + " does not take " + mode_name(c.mode) + " commands");
      if (j.mode == CommandMode::velocity && position_like) j.target = j.current;
      j.mode = c.mode;
      j.commanded_at = clock_();
      accepted = true;
      if (position_like) {
        j.target = std::clamp(c.value, j.limits.lower, j.limits.upper);
        // A speed of 0 (or none) means as fast as the limits allow, as a plain position command.
        const double speed = std::abs(c.speed);
        j.speed =
            c.mode == CommandMode::position_speed && speed > 0 ? std::min(speed, j.limits.velocity) : j.limits.velocity;
        j.rate = 0.0;
      } else {
        j.rate = std::clamp(c.value, -j.limits.velocity, j.limits.velocity);
      }
    }
  }
  if (!accepted) return;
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
    // Stale: hold where the joints are now, zero every rate, and tell the backend to stop.
    std::vector<JointCommand> zero;
    for (auto& j : joints_) {
      j.target = j.current;
      if (j.mode == CommandMode::velocity) zero.push_back({j.name, CommandMode::velocity, 0.0});
      j.rate = 0.0;
    }
    if (!zero.empty()) backend_.write(zero);
    backend_.stop();
    stopped_ = true;
    return;
  }
  bool any_velocity = false;
  for (const auto& j : joints_) any_velocity = any_velocity || j.mode == CommandMode::velocity;
  if (any_velocity)
    for (const auto& s : backend_.read())
      for (auto& j : joints_)
        if (j.name == s.joint && j.mode == CommandMode::velocity) j.current = s.position;
  std::vector<JointCommand> out;
  for (auto& j : joints_) {
    if (j.mode == CommandMode::velocity) {
      // A rate no longer renewed stops, whatever the other joints are told.
      if (now - j.commanded_at > options_.stale_after) j.rate = 0.0;
      // Never drive past a limit: a rate that would cross it before the next tick (one tick interval ahead) is cut
      // to the one that reaches it.
      const double ahead = std::max(dt, 1e-3);
      const double v = std::clamp(j.rate, std::min(0.0, (j.limits.lower - j.current) / ahead),
                                  std::max(0.0, (j.limits.upper - j.current) / ahead));
      out.push_back({j.name, CommandMode::velocity, v});
      continue;
    }
    // The target itself once within a step (current + (target - current) can round one ulp past a limit), and
    // never outside the range.
    const double step = j.speed * dt, gap = j.target - j.current;
    j.current = std::clamp(std::abs(gap) <= step ? j.target : j.current + std::copysign(step, gap), j.limits.lower,
                           j.limits.upper);
    out.push_back({j.name, CommandMode::position, j.current});
  }
  backend_.write(out);
}

void SafeActuators::stop() {
  for (auto& j : joints_) {
    j.target = j.current;
    j.rate = 0.0;
  }
  backend_.stop();
  stopped_ = true;
}

void SafeActuators::rest() {
  std::vector<JointCommand> out;
  for (auto& j : joints_) {
    j.rate = 0.0;
    if (!j.caps.position_mode) {
      out.push_back({j.name, CommandMode::velocity, 0.0});
      continue;
    }
    const auto it = options_.rest.find(j.name);
    j.mode = CommandMode::position;
    j.current = j.target = std::clamp(it == options_.rest.end() ? 0.0 : it->second, j.limits.lower, j.limits.upper);
    out.push_back({j.name, CommandMode::position, j.current});
  }
  backend_.write(out);
}

double SafeActuators::sent(const JointName& name) const {
  return const_cast<SafeActuators*>(this)->joint(name).current;
}

double SafeActuators::sent_velocity(const JointName& name) const {
  return const_cast<SafeActuators*>(this)->joint(name).rate;
}

}  // namespace gazelab
