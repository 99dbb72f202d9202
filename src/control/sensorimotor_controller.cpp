#include "gazelab/control/sensorimotor_controller.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace gazelab {
namespace {

// One eye's pan and the common tilt as the encoders read them: positions (rad) and rates (rad/s).
struct EyeReading {
  Eigen::Vector2d q = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero();
};
EyeReading read_eye(const std::vector<JointState>& joints, const JointName& pan, const JointName& tilt) {
  EyeReading r;
  for (const auto& st : joints)
    for (int i = 0; i < 2; ++i)
      if (st.joint == (i == 0 ? pan : tilt)) {
        r.q[i] = st.position;
        r.v[i] = st.velocity;
      }
  return r;
}

}  // namespace

SensorimotorController::SensorimotorController(const SensorimotorOptions& options, const Joints& joints,
                                               std::array<size_t, 2> cameras,
                                               std::map<JointName, Eigen::Vector3d> gyro_axes,
                                               std::map<JointName, double> max_velocity)
    : o_(options),
      joints_(joints),
      noise_(3, options.exploration),
      axes_(std::move(gyro_axes)),
      vmax_(std::move(max_velocity)),
      neck_pan_pd_(options.neck_pan_pd[0], options.neck_pan_pd[1]),
      neck_tilt_pd_(options.neck_tilt_pd[0], options.neck_tilt_pd[1]) {
  Eye first;
  first.camera = cameras[0];
  first.pan = joints.pan;
  eyes_.push_back(first);
  if (!joints.second_pan.empty()) {
    Eye second;
    second.camera = cameras[1];
    second.pan = joints.second_pan;
    eyes_.push_back(second);
  }
  for (auto& e : eyes_) {
    e.rls = InverseJacobianRls(2, 2, o_.rls);
    e.map = NeuralGas(2, 2, o_.map);
  }
  neck_gas_ = NeuralGas(2, 1, o_.neck_map_options);
  if (o_.vor)
    for (const auto& j : {joints.pan, joints.tilt, joints.second_pan})
      if (!j.empty()) {
        if (!axes_.count(j)) throw std::invalid_argument("the VOR needs joint " + j + "'s axis in the gyro's frame");
        vor_.emplace(j, Vor(o_.vor_options));
      }
  if (!o_.load.empty()) load(o_.load);
}

std::vector<JointName> SensorimotorController::required_joints() const {
  std::vector<JointName> out{joints_.pan, joints_.tilt};
  if (!joints_.second_pan.empty()) out.push_back(joints_.second_pan);
  if (o_.neck) out.insert(out.end(), {joints_.neck_pan, joints_.neck_tilt});
  return out;
}

void SensorimotorController::run_eye(Eye& eye, const Percept& p, const Eigen::Vector2d& q, const Eigen::Vector2d& v,
                                     bool learn_now, const Eigen::Vector2d& head_rate) {
  eye.valid = eye.camera < p.targets.size() && p.targets[eye.camera].valid && eye.camera < p.cameras.size();
  if (!eye.valid) {
    eye.last_s.reset();
    eye.had_target = false;
    eye.in_trial = false;
    eye.saccade_left = 0;
    eye.landing = false;
    eye.rate.setZero();
    eye.last_direction.reset();
    eye.target_rate.setZero();
    eye.slip.reset();
    return;
  }
  const Intrinsics& K = p.cameras[eye.camera];
  const Eigen::Vector2d s = p.targets[eye.camera].pixel - K.centre();
  const std::optional<Eigen::Vector2d> s_before = eye.last_s;
  const double error_deg = std::atan(s.norm() / K.fx) * 180.0 / 3.141592653589793;
  // Eq. 9's learning: the step just made, as (Δs, Δq).
  if (learn_now && eye.last_s && eye.last_q && (s - *eye.last_s).norm() >= o_.min_change_px)
    eye.rls.update(s - *eye.last_s, q - *eye.last_q);
  eye.last_s = s;
  eye.last_q = q;

  // A saccade just ended: where it landed.
  if (eye.landing) eye.landing_deg = error_deg;
  eye.landing = false;
  // The trial: a training pair once the error is zeroed (eq. 10).
  if (eye.in_trial) {
    ++eye.trial_steps;
    if (s.norm() < o_.foveated_px) {
      // The whole joint motion (the gaze's: the eye's in the head plus the neck's, which is the eye's alone while
      // the neck is still, and what the eye would have had to turn had the neck not moved), plus (past the paper,
      // map_residual) the few pixels still left, through C.
      const Eigen::Vector2d dq = q - eye.q0 + (neck_q_ - eye.neck0) -
                                 (o_.map_residual ? Eigen::Vector2d(eye.rls.C() * s) : Eigen::Vector2d::Zero());
      if (o_.learn_saccades) eye.map.train(eye.s0, dq);
      eye.foveate_steps = eye.trial_steps;
      eye.in_trial = false;
    } else if (eye.trial_steps > o_.max_trial_steps) {
      eye.in_trial = false;
    }
  }
  const bool onset = !eye.in_trial && (s.norm() > o_.saccade_threshold_px || !eye.had_target);
  if (onset) {
    eye.in_trial = true;
    eye.trial_steps = 0;
    eye.s0 = s;
    eye.q0 = q;
    eye.neck0 = neck_q_;
    eye.onset = 1.0;
    if (o_.saccades && eye.map.samples() >= o_.map_min_samples) {
      eye.goal = q + neck_q_ + eye.map.predict(s);  // where the gaze goes: the eye's goal plus the neck's pose
      eye.saccade_left = o_.saccade_steps + (o_.ballistic_saccades ? 2 : 0);  // ballistic: a cap, not the end
      eye.tick_t = p.t;
    }
  } else if (eye.saccade_left > 0 && o_.retarget_saccades) {
    // A saccade under way: this frame's error, read from where the eye is now, renews its goal: through the map
    // where it was trained (errors above the threshold), through C nearer the fovea, where C was learned.
    eye.goal = neck_q_ + (s.norm() > o_.saccade_threshold_px ? Eigen::Vector2d(q + eye.map.predict(s))
                                                             : Eigen::Vector2d(q - eye.rls.C() * s));
  }
  eye.had_target = true;

  if (eye.saccade_left > 0) {
    // The map's motion, commanded as rates over the next frames (the joints take velocities).
    const double dt = p.dt > 0 ? p.dt : 0.04;
    if (o_.ballistic_saccades) {
      // Renewed at the gyro's rate until its model rests on the goal (ballistic() ends it), at the latest after
      // saccade_steps frames; a rate left standing after it would carry the eye past the goal.
      eye.rate = ballistic(eye, eye.goal - neck_q_, p.t, q, v);
      if (eye.saccade_left > 0 && --eye.saccade_left == 0) {
        eye.rate.setZero();
        eye.landing = true;
      }
    } else {
      // From where the eye will be when this rate reaches the joints (saccade_lead), or from where it is.
      const Eigen::Vector2d from = o_.saccade_lead ? Eigen::Vector2d(q + in_flight(eye) * o_.latency) : q;
      eye.rate = o_.saccade_step_gain * (eye.goal - neck_q_ - from) / dt;
      eye.landing = --eye.saccade_left == 0;
    }
  } else {
    eye.rate = -o_.gain * eye.rls.C() * s;  // eqs. 6-7
  }
  // Pursuit (past the paper): the target's rate in the world, as the eye joints would have to turn to follow it.
  const Eigen::Vector2d direction = q - eye.rls.C() * s;  // where the eye would point to foveate it
  // A jump (a trial's onset) and the saccade after it are no motion to pursue: the estimate starts again after.
  // With C off by a share e, q - C s moves by e times the eye's own rate: after a saccade the estimate waits two
  // frames for the eye to settle, or its error would feed the saccade's speed back.
  if (onset || eye.saccade_left > 0 || eye.landing) {
    eye.last_direction.reset();
    eye.target_rate.setZero();
    eye.pursuit_wait = 2;
  }
  if (eye.pursuit_wait > 0) {
    --eye.pursuit_wait;
    eye.last_direction.reset();
  }
  // The retinal slip: q - C s is where the target lies in joint angles, so with the target still in the world
  // C s changes at the gaze's rate in space (the eye's rate plus the head's); a frame's jump, a saccade commanded
  // or just ended, or the eye settling after one is no slip to learn from: as for pursuit, the previous frame's
  // direction is there only when none of them touched the interval.
  eye.slip.reset();
  if (s_before && eye.last_direction && p.dt > 0 && !onset && eye.saccade_left == 0 && !eye.landing)
    eye.slip = Eigen::Vector2d(eye.rls.C() * (s - *s_before) / p.dt);
  if (o_.pursuit > 0 && eye.last_direction && p.dt > 0) {
    const Eigen::Vector2d rate = (direction - *eye.last_direction) / p.dt + head_rate;
    eye.target_rate += o_.pursuit * (rate - eye.target_rate);
    if (eye.saccade_left == 0) eye.rate += eye.target_rate;  // the VOR, when on, adds the head's part
  }
  eye.last_direction = direction;
}

std::vector<JointCommand> SensorimotorController::update(const Percept& p) {
  promote(p.t);
  for (auto& e : eyes_) {
    e.landing_deg = e.foveate_steps = std::nan("");
    e.onset = 0.0;
  }
  // C is learned while nothing but the eyes turns the view (the paper's first stage: the neck still).
  const bool head_still = !neck_active_ && (!p.gyro || p.gyro->norm() < 0.02);  // rad/s, above the gyro's noise
  if (o_.learn_jacobian && noise_.sigma() < o_.learn_until_sigma) jacobian_done_ = true;
  const bool learn_now = o_.learn_jacobian && !jacobian_done_ && head_still;
  if (o_.neck) neck_q_ = read_eye(p.joints, joints_.neck_pan, joints_.neck_tilt).q;
  std::vector<EyeReading> read;
  for (auto& e : eyes_) {
    read.push_back(read_eye(p.joints, e.pan, joints_.tilt));
    // The head's rotation about this eye's pan and tilt axes (rad/s), so that pursuit follows the target in the
    // world while the VOR takes care of the head.
    Eigen::Vector2d head_rate = Eigen::Vector2d::Zero();
    if (p.gyro && o_.vor && p.t >= o_.vor_from)
      for (int i = 0; i < 2; ++i)
        if (auto a = axes_.find(i == 0 ? e.pan : joints_.tilt); a != axes_.end())
          head_rate[i] = Vor::project(*p.gyro, a->second);
    run_eye(e, p, read.back().q, read.back().v, learn_now, head_rate);
  }

  teach_vor(p.t);

  sigma_ = 0.0;
  eta_.setZero();
  // Exploration while there is something to learn from: a target in view.
  if (o_.learn_jacobian && !jacobian_done_ && eyes_.front().valid) {
    sigma_ = noise_.sigma();
    eta_ = noise_.next();
  }
  if (o_.neck) {
    std::vector<Eigen::Vector2d> q;
    for (const auto& r : read) q.push_back(r.q);
    run_neck(p, q);
  }
  // This frame's decision goes out now and reaches the joints after the loop's latency; until then the gyro's
  // renewals act on the one before it.
  Decision d = decision();
  combine(d);
  if (o_.latency > 0.0)
    on_the_way_.push(p.t + o_.latency, d);
  else
    arrive(d, p.t);
  return commands(p.t);
}

void SensorimotorController::run_neck(const Percept& p, const std::vector<Eigen::Vector2d>& q) {
  neck_onset_ = 0.0;
  // The third phase begins once the eye loops work: every eye's map holds its pairs. Until then the neck is still.
  if (!neck_active_)
    neck_active_ = std::all_of(eyes_.begin(), eyes_.end(),
                               [&](const Eye& e) { return e.map.samples() >= o_.neck_after_map_samples; });
  if (!neck_active_) {
    neck_pan_rate_ = neck_tilt_rate_ = 0.0;
    return;
  }
  const double dt = p.dt > 0 ? p.dt : 0.04;
  double q1 = 0.0;
  for (const auto& st : p.joints)
    if (st.joint == joints_.neck_pan) q1 = st.position;
  // Eq. 13: each eye's predicted position, its current one plus the saccade the map commands (its goal).
  std::vector<Eigen::Vector2d> predicted;
  for (size_t k = 0; k < eyes_.size(); ++k)
    predicted.push_back(eyes_[k].saccade_left > 0 ? Eigen::Vector2d(eyes_[k].goal - neck_q_) : q[k]);
  const auto mean_pan = [](const std::vector<Eigen::Vector2d>& v) {
    return v.size() > 1 ? 0.5 * (v[0][0] + v[1][0]) : v[0][0];
  };
  // Eq. 12's trial: a training pair once the eyes are centred in their orbits after a gaze shift.
  if (neck_trial_.active) {
    ++neck_trial_.steps;
    if (std::abs(mean_pan(q)) < o_.neck_centred && !neck_trial_.saccade) {
      // The neck's whole motion once the eyes' mean pan is zeroed: its motion so far plus that mean pan, the part
      // eq. 11 still has to turn (the VOR holds the gaze meanwhile).
      if (o_.learn_neck_map)
        neck_gas_.train(neck_trial_.x, Eigen::VectorXd::Constant(1, q1 - neck_trial_.q0 + mean_pan(q)));
      neck_trial_.active = false;
    } else if (neck_trial_.steps > o_.neck_max_trial_steps) {
      neck_trial_.active = false;
      neck_trial_.saccade = false;
    }
  }
  if (eyes_.front().onset > 0.5) {
    neck_trial_ = NeckTrial{};
    neck_trial_.active = true;
    neck_trial_.x = {predicted[0][0], predicted.back()[0]};
    neck_trial_.q0 = q1;
    neck_onset_ = 1.0;
    if (o_.neck_map && neck_gas_.samples() >= o_.neck_map_min_samples) {
      neck_trial_.saccade = true;
      neck_trial_.goal = q1 + neck_gas_.predict(neck_trial_.x)[0];
    }
  }
  if (neck_trial_.saccade) {
    // The map's motion as a rate per frame, from where the neck will be when the rate reaches it.
    const double from = q1 + (arrived_ ? arrived_->neck_pan : 0.0) * o_.latency;
    neck_pan_rate_ = (neck_trial_.goal - from) / dt;
    if (std::abs(neck_trial_.goal - q1) < 0.25 * 3.141592653589793 / 180.0) neck_trial_.saccade = false;
    neck_pan_pd_.reset();  // the PD takes over from here without a derivative across the map's motion
  } else {
    neck_pan_rate_ = neck_pan_pd_.update(mean_pan(o_.neck_predicted ? predicted : q), 0.0, p.dt);  // eq. 11
  }
  neck_tilt_rate_ = neck_tilt_pd_.update((o_.neck_predicted ? predicted : q)[0][1], 0.0, p.dt);  // eq. 14
}

Eigen::Vector2d SensorimotorController::in_flight(const Eye& eye) const {
  if (!arrived_) return Eigen::Vector2d::Zero();
  const Rates r = combined(*arrived_);
  return {&eye == &eyes_.front() ? r.pan : r.second, r.tilt};
}

SensorimotorController::Decision SensorimotorController::decision() const {
  Decision d;
  for (const auto& e : eyes_) {
    d.rates.push_back(e.rate);
    d.goals.push_back(o_.ballistic_saccades && e.saccade_left > 0 ? std::optional(e.goal) : std::nullopt);
    d.valid.push_back(e.valid);
  }
  d.eta = eta_;
  d.neck_pan = neck_pan_rate_;
  d.neck_tilt = neck_tilt_rate_;
  return d;
}

void SensorimotorController::arrive(const Decision& d, double t) {
  // A ballistic saccade's goal that arrives starts (or renews) its braking curve from here.
  for (size_t k = 0; k < eyes_.size() && k < d.goals.size(); ++k)
    if (d.goals[k]) {
      eyes_[k].arrived = false;
      eyes_[k].tick_t = t;
    }
  arrived_ = d;
}

void SensorimotorController::promote(double t) {
  for (const Decision& d : on_the_way_.pop_due(t)) arrive(d, t);
}

void SensorimotorController::teach_vor(double t) {
  // Only once the VOR acts: before vor_from its output is not added, and the slip would teach it nothing true.
  if (vor_.empty() || !o_.vor_options.learn_gain || t < o_.vor_from) return;
  const auto teach = [&](const JointName& joint, const std::optional<Eigen::Vector2d>& slip, int axis) {
    if (auto v = vor_.find(joint); v != vor_.end() && slip) v->second.on_slip(t, (*slip)[axis]);
  };
  const Eye& first = eyes_.front();
  teach(first.pan, first.slip, 0);
  teach(joints_.tilt, first.slip, 1);  // the common tilt learns from the dominant eye
  if (eyes_.size() < 2) return;
  const Eye& second = eyes_[1];
  if (second.valid) {
    teach(second.pan, second.slip, 0);
  } else if (auto a = vor_.find(first.pan), b = vor_.find(second.pan); a != vor_.end() && b != vor_.end()) {
    b->second.set_gain(a->second.gain());  // without a target of its own it turns with the first, its VOR too
  }
}

SensorimotorController::Rates SensorimotorController::combined(const Decision& d) const {
  const Eigen::Vector2d& first = d.rates.front();
  Rates r;
  r.pan = first[0];
  r.tilt = first[1];
  r.second = first[0];  // a second eye without a target of its own turns with the first
  if (d.rates.size() > 1 && d.valid[1]) {
    r.second = d.rates[1][0];
    r.tilt = d.valid[0] ? 0.5 * (first[1] + d.rates[1][1]) : d.rates[1][1];  // averaged (Sec. 4.2)
  }
  r.pan += d.eta[0];
  r.tilt += d.eta[1];
  r.second += d.eta[2];
  return r;
}

void SensorimotorController::combine(const Decision& d) {
  const Rates r = combined(d);
  pan_rate_ = r.pan;
  tilt_rate_ = r.tilt;
  second_rate_ = r.second;
  neck_pan_rate_ = d.neck_pan;
  neck_tilt_rate_ = d.neck_tilt;
}

Eigen::Vector2d SensorimotorController::ballistic(Eye& eye, const Eigen::Vector2d& goal, double t,
                                                  const Eigen::Vector2d& q, const Eigen::Vector2d& v) {
  // Each axis on the braking curve towards the goal from where the encoders put the eye now: the fastest rate
  // from which it still stops there at the planned acceleration, capped at the joint's speed, and taken for the
  // distance left once the current rate has acted for a tick. Renewed at the gyro's rate between frames.
  const double dt = t - eye.tick_t;
  const double tick = dt > 1e-6 ? dt : 0.005;
  eye.tick_t = t;
  Eigen::Vector2d rate;
  const JointName* joint[2] = {&eye.pan, &joints_.tilt};
  for (int i = 0; i < 2; ++i) {
    const double e = goal[i] - q[i] - 0.5 * v[i] * tick;
    const auto m = vmax_.find(*joint[i]);
    const double vmax = m != vmax_.end() && m->second > 0 ? m->second : 1e9;
    // Within a tick of the goal, the rate that covers what is left in one tick: the braking curve's rate there
    // would carry the eye past the goal and back, tick after tick, and it would never come to rest on it.
    const double braking = std::sqrt(2.0 * o_.saccade_accel * std::abs(e));
    rate[i] = std::copysign(std::min({vmax, braking, std::abs(e) / tick}), e);
  }
  // On the goal and nearly still: the saccade is over, and the eye is told to stop there.
  if ((goal - q).norm() < 2e-3 && v.norm() < 0.05) {
    eye.saccade_left = 0;
    eye.landing = true;
    eye.arrived = true;
    rate.setZero();
  }
  return rate;
}

std::vector<JointCommand> SensorimotorController::on_gyro(double t, const Eigen::Vector3d& omega,
                                                          const std::vector<JointState>& joints) {
  promote(t);
  for (auto& [joint, vor] : vor_) vor.on_gyro(t, Vor::project(omega, axes_.at(joint)));
  if (!arrived_) return {};
  // The decision that has reached the joints, with each ballistic saccade's rate renewed from the encoders.
  Decision d = *arrived_;
  bool moving = false;
  const Eigen::Vector2d neck =
      o_.neck ? read_eye(joints, joints_.neck_pan, joints_.neck_tilt).q : Eigen::Vector2d::Zero();
  for (size_t k = 0; k < eyes_.size() && k < d.goals.size(); ++k)
    if (d.goals[k]) {
      Eye& e = eyes_[k];
      const EyeReading r = read_eye(joints, e.pan, joints_.tilt);
      d.rates[k] = e.arrived ? Eigen::Vector2d::Zero() : ballistic(e, *d.goals[k] - neck, t, r.q, r.v);
      moving = true;
    }
  if (vor_.empty() && !moving) return {};
  combine(d);
  return commands(t);
}

std::vector<JointCommand> SensorimotorController::commands(double t) {
  std::vector<JointCommand> out;
  auto add = [&](const JointName& j, double rate) {
    if (j.empty()) return;
    if (auto v = vor_.find(j); v != vor_.end()) {
      const double vor = v->second.command(t);
      if (t >= o_.vor_from) rate += vor;
    }
    if (auto m = vmax_.find(j); m != vmax_.end() && m->second > 0) rate = std::clamp(rate, -m->second, m->second);
    out.push_back({j, CommandMode::velocity, rate});
  };
  add(joints_.pan, pan_rate_);
  add(joints_.tilt, tilt_rate_);
  add(joints_.second_pan, second_rate_);
  if (o_.neck) {
    add(joints_.neck_pan, neck_pan_rate_);
    add(joints_.neck_tilt, neck_tilt_rate_);
  }
  return out;
}

std::vector<std::string> SensorimotorController::diagnostic_names() const {
  std::vector<std::string> names{"exploration_sigma",   "jacobian_samples", "map_samples", "saccade_onset",
                                 "saccade_landing_deg", "foveate_steps",    "vor_weight",  "vor_gain"};
  if (eyes_.size() > 1)
    for (const char* n : {"jacobian_samples", "map_samples", "saccade_onset", "saccade_landing_deg", "foveate_steps"})
      names.push_back(joints_.second_prefix + "_" + n);
  if (o_.neck) names.insert(names.end(), {"neck_phase", "neck_map_samples", "neck_onset"});
  return names;
}

std::vector<double> SensorimotorController::diagnostics() const {
  const auto eye = [](const Eye& e) {
    return std::vector<double>{static_cast<double>(e.rls.samples()), static_cast<double>(e.map.samples()), e.onset,
                               e.landing_deg, e.foveate_steps};
  };
  const Eye& e = eyes_.front();
  const Vor* vor = vor_.empty() ? nullptr : &vor_.at(joints_.pan);
  const std::vector<double> first = eye(e);
  std::vector<double> out{sigma_,
                          first[0],
                          first[1],
                          first[2],
                          first[3],
                          first[4],
                          vor ? vor->weight() : std::nan(""),
                          vor ? vor->gain() : std::nan("")};
  if (eyes_.size() > 1) {
    const std::vector<double> second = eye(eyes_[1]);
    out.insert(out.end(), second.begin(), second.end());
  }
  if (o_.neck) out.insert(out.end(), {neck_active_ ? 1.0 : 0.0, static_cast<double>(neck_gas_.samples()), neck_onset_});
  return out;
}

std::vector<LearnedJacobian> SensorimotorController::learned_jacobians() const {
  std::vector<LearnedJacobian> out;
  for (const auto& e : eyes_) out.push_back(LearnedJacobian{e.camera, {e.pan, joints_.tilt}, e.rls.C()});
  return out;
}

std::string SensorimotorController::learned_state() const {
  nlohmann::ordered_json j;
  j["controller"] = "sensorimotor";
  j["eyes"] = nlohmann::json::array();
  for (const auto& e : eyes_)
    j["eyes"].push_back(
        {{"pan", e.pan}, {"tilt", joints_.tilt}, {"jacobian", e.rls.to_json()}, {"map", e.map.to_json()}});
  if (o_.neck) j["neck_map"] = neck_gas_.to_json();
  if (!vor_.empty()) {
    j["vor_gains"] = nlohmann::ordered_json::object();
    for (const auto& [joint, vor] : vor_) j["vor_gains"][joint] = vor.gain();
  }
  return j.dump(1) + "\n";
}

void SensorimotorController::load(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("cannot read " + file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    const auto& eyes = j.at("eyes");
    for (size_t i = 0; i < eyes_.size() && i < eyes.size(); ++i) {
      eyes_[i].rls = InverseJacobianRls::from_json(eyes[i].at("jacobian"));
      eyes_[i].map = NeuralGas::from_json(eyes[i].at("map"));
    }
    if (o_.load_neck_map && j.contains("neck_map")) neck_gas_ = NeuralGas::from_json(j["neck_map"]);
    // A VOR that learns its gain goes on from the gains learned before; a set gain stays as set.
    if (o_.vor_options.learn_gain && j.contains("vor_gains"))
      for (auto& [joint, vor] : vor_)
        if (j["vor_gains"].contains(joint)) vor.set_gain(j["vor_gains"][joint].get<double>());
  } catch (const std::exception& e) {
    throw std::invalid_argument(file + ": not a sensorimotor controller's learned.json (" + e.what() + ")");
  }
}

}  // namespace gazelab
