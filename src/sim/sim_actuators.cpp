#include "gazelab/sim/sim_actuators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gazelab/core/units.hpp"

namespace gazelab {
namespace {

const mjtNum* numeric(const mjModel* m, const std::string& name, int size) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (id < 0) return nullptr;
  if (m->numeric_size[id] != size)
    throw std::invalid_argument("<numeric name=\"" + name + "\"> needs " + std::to_string(size) + " values");
  return m->numeric_data + m->numeric_adr[id];
}

}  // namespace

ServoModel ServoModel::from_model(const mjModel* m, JointRole role) {
  const std::string name = "servo:" + std::string(role_name(role));
  const mjtNum* p = numeric(m, name, 4);
  if (!p) throw std::invalid_argument("the head file has no <numeric name=\"" + name + "\">");
  const int j = mj_name2id(m, mjOBJ_JOINT, std::string(role_name(role)).c_str());
  ServoModel s;
  const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
  s.joint_mid = 0.5 * (lo + hi);
  s.joint_half = 0.5 * (hi - lo);
  const double resolution = deg2rad(p[0]);
  s.half_ticks = static_cast<int>(std::lround(s.joint_half / resolution));
  if (s.half_ticks < 1 || s.half_ticks > 127) throw std::invalid_argument(name + ": range needs 1..127 ticks a side");
  s.tick_angle = s.joint_half / s.half_ticks;  // shaft and joint agree at the ends
  s.max_speed = deg2rad(p[1]);
  s.max_accel = deg2rad(p[2]);
  s.linkage = p[3];
  if (s.linkage < 0.0 || s.linkage >= 0.5) throw std::invalid_argument(name + ": linkage must be in [0, 0.5)");
  return s;
}

double ServoModel::joint_of_shaft(double s) const {
  const double S = half_ticks * tick_angle;
  const double x = s / S;
  return joint_mid + joint_half * (x * (1.0 - linkage) + linkage * x * x * x);
}

double ServoModel::joint_rate_of_shaft(double s) const {
  const double S = half_ticks * tick_angle;
  const double x = s / S;
  return joint_half / S * ((1.0 - linkage) + 3.0 * linkage * x * x);
}

double ServoModel::shaft_of_joint(double q) const {
  const double S = half_ticks * tick_angle;
  double lo = -S, hi = S;
  if (q <= joint_of_shaft(lo)) return lo;
  if (q >= joint_of_shaft(hi)) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (joint_of_shaft(mid) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

int ServoModel::tick_of_joint(double q) const {
  // The nearest tick in joint angle: the linkage makes ticks unevenly spaced at the joint.
  const double s = shaft_of_joint(q);
  const int below = std::clamp(static_cast<int>(std::floor(s / tick_angle)) + neutral_tick, min_tick(), max_tick());
  const int above = std::min(below + 1, max_tick());
  return std::abs(joint_of_tick(above) - q) < std::abs(joint_of_tick(below) - q) ? above : below;
}

SimActuators::SimActuators(World& world) : world_(world) {
  const mjModel* m = world_.model();
  if (const mjtNum* p = numeric(m, "servo_update_period", 1)) update_period_ = p[0];
  const auto roles = world_.roles();
  for (JointRole role : roles) {
    Servo s{.role = role,
            .actuator = world_.actuator_id(role),
            .kv_over_kp = 0.0,
            .model = ServoModel::from_model(m, role)};
    if (s.actuator < 0) throw std::invalid_argument("the head has no actuator named " + std::string(role_name(role)));
    const mjtNum kp = m->actuator_gainprm[mjNGAIN * s.actuator];
    s.kv_over_kp = -m->actuator_biasprm[mjNBIAS * s.actuator + 2] / kp;
    // Power-on: the servo holds where the joint is, and the first serial slots are staggered along the line.
    s.shaft = s.model.shaft_of_joint(world_.joint_position(role));
    s.target_shaft = s.shaft;
    s.target_tick = s.model.tick_of_joint(world_.joint_position(role));
    s.next_slot = world_.time() + update_period_ * static_cast<double>(servos_.size()) / roles.size();
    servos_.push_back(s);
  }
  advance();
}

SimActuators::Servo& SimActuators::find(JointRole role) {
  for (auto& s : servos_)
    if (s.role == role) return s;
  throw std::invalid_argument("this head has no joint " + std::string(role_name(role)));
}

const ServoModel& SimActuators::servo(JointRole role) const {
  return const_cast<SimActuators*>(this)->find(role).model;
}

int SimActuators::target_tick(JointRole role) const { return const_cast<SimActuators*>(this)->find(role).target_tick; }

std::vector<JointCapabilities> SimActuators::capabilities() const {
  std::vector<JointCapabilities> caps;
  for (const auto& s : servos_) {
    caps.push_back({.role = s.role,
                    .min_position = s.model.joint_of_tick(s.model.min_tick()),
                    .max_position = s.model.joint_of_tick(s.model.max_tick()),
                    .max_velocity = s.model.max_speed * s.model.joint_rate_of_shaft(0.0),
                    .resolution = 2.0 * s.model.joint_half / (2 * s.model.half_ticks),
                    .position_mode = true,
                    .velocity_mode = false});
  }
  return caps;
}

void SimActuators::write(const std::vector<JointCommand>& commands) {
  for (const auto& c : commands) {
    if (c.mode != CommandMode::position) throw std::invalid_argument("hobby servos take position commands only");
    Servo& s = find(c.role);
    s.pending_tick = s.model.tick_of_joint(c.value);
  }
}

std::vector<JointState> SimActuators::read() {
  std::vector<JointState> out;
  for (const auto& s : servos_) out.push_back({s.role, world_.joint_position(s.role), world_.joint_velocity(s.role)});
  return out;
}

void SimActuators::stop() {
  for (auto& s : servos_) {
    s.pending_tick = -1;
    s.target_tick = s.model.tick_of_joint(world_.joint_position(s.role));
    s.target_shaft = (s.target_tick - s.model.neutral_tick) * s.model.tick_angle;
  }
}

void SimActuators::advance() {
  const double t = world_.time();
  const double dt = world_.timestep();
  mjData* d = world_.data();
  for (auto& s : servos_) {
    while (t + 1e-9 >= s.next_slot) {
      if (s.pending_tick >= 0) {
        s.target_tick = s.pending_tick;
        s.target_shaft = (s.target_tick - s.model.neutral_tick) * s.model.tick_angle;
        s.pending_tick = -1;
      }
      s.next_slot += update_period_;
    }
    // Time-optimal approach under speed and acceleration limits: brake so as to stop on the target.
    const double err = s.target_shaft - s.shaft;
    const double a = s.model.max_accel;
    const double v_want = std::copysign(std::min(s.model.max_speed, std::sqrt(2.0 * a * std::abs(err))), err);
    s.shaft_rate += std::clamp(v_want - s.shaft_rate, -a * dt, a * dt);
    const double next = s.shaft + s.shaft_rate * dt;
    if ((s.target_shaft - next) * err <= 0.0) {
      s.shaft = s.target_shaft;
      s.shaft_rate = 0.0;
    } else {
      s.shaft = next;
    }
    const double q_ref = s.model.joint_of_shaft(s.shaft);
    const double qd_ref = s.model.joint_rate_of_shaft(s.shaft) * s.shaft_rate;
    d->ctrl[s.actuator] = q_ref + s.kv_over_kp * qd_ref;
  }
}

}  // namespace gazelab
