#include "gazelab/control/partitioned_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gazelab {
namespace {

const JointCapabilities& cap_of(const std::vector<JointCapabilities>& caps, const JointName& joint) {
  for (const auto& c : caps)
    if (c.joint == joint) {
      // Table 2's gains are in servo ticks: a continuous joint has none to scale them by.
      if (c.resolution <= 0) throw std::invalid_argument("the partitioned controller needs a tick size for " + joint);
      return c;
    }
  throw std::invalid_argument("the partitioned controller needs joint " + joint);
}

// A joint's measured angle from `from`, as read with the frame; `otherwise` (its command) when the percept lacks it.
double measured(const Percept& in, const JointName& joint, double from, double otherwise) {
  for (const auto& j : in.joints)
    if (j.joint == joint) return j.position - from;
  return otherwise;
}

double initial_of(const std::map<JointName, double>& initial, const JointName& role) {
  auto it = initial.find(role);
  return it == initial.end() ? 0.0 : it->second;
}

}  // namespace

PartitionedController::PartitionedController(PartitionedOptions options, const std::vector<JointCapabilities>& caps,
                                             const std::map<JointName, double>& initial, Joints roles)
    : options_(options) {
  for (int i = 0; i < 2; ++i) {
    Axis& a = axes_[i];
    a.eye = roles[i][0];
    a.neck = roles[i][1];
    a.right_eye = roles[i][2];
    a.eye_gains = i == 0 ? options_.eye_horizontal : options_.eye_vertical;
    a.neck_gains = i == 0 ? options_.neck_horizontal : options_.neck_vertical;
    const auto& e = cap_of(caps, a.eye);
    const auto& n = cap_of(caps, a.neck);
    const auto& r = cap_of(caps, a.right_eye);
    a.eye_tick = e.resolution;
    a.neck_tick = n.resolution;
    a.right_tick = r.resolution;
    a.eye0 = initial_of(initial, a.eye);
    a.neck0 = initial_of(initial, a.neck);
    a.right0 = initial_of(initial, a.right_eye);
    // Limits as deviations in ticks from the initial pose.
    a.eye_lo = (e.min_position - a.eye0) / a.eye_tick;
    a.eye_hi = (e.max_position - a.eye0) / a.eye_tick;
    a.neck_lo = (n.min_position - a.neck0) / a.neck_tick;
    a.neck_hi = (n.max_position - a.neck0) / a.neck_tick;
    a.right_lo = (r.min_position - a.right0) / a.right_tick;
    a.right_hi = (r.max_position - a.right0) / a.right_tick;
  }
}

std::vector<JointName> PartitionedController::required_joints() const {
  return {axes_[0].neck, axes_[1].neck, axes_[0].eye, axes_[1].eye, axes_[0].right_eye, axes_[1].right_eye};
}

// eq. 6 with the predictor in front and the dead zone F1: the eye's motor command in ticks for this frame.
double PartitionedController::eye_step(Axis& a, std::optional<double> raw, std::optional<double>& last_raw,
                                       std::optional<double>& last_error) {
  if (!raw) {
    last_raw.reset();
    last_error.reset();
    return 0.0;
  }
  double e = *raw;
  // Linear prediction of the next error, as the prediction cue does for positions.
  if (options_.predictor && last_raw) e += *raw - *last_raw;
  last_raw = raw;
  const double dead = options_.dead_zone_px * static_cast<double>(options_.tracking_width) / options_.full_width;
  if (std::abs(e) < dead) e = 0.0;
  const double de = last_error ? e - *last_error : 0.0;
  last_error = e;
  return a.eye_gains.kp * e + a.eye_gains.kd * de;
}

std::optional<double> PartitionedController::pursue(Axis& a, int eye, std::optional<double> error, double measured_gaze,
                                                    double t, double focal) {
  if (!error) {
    a.pursuing[eye] = false;
    return std::nullopt;
  }
  if (!(focal > 0)) throw std::invalid_argument("predictive pursuit needs the camera's focal length");
  // The target's direction: where the eye looks plus where in its image the target is.
  const double theta = measured_gaze + std::atan(*error / focal);
  cv::KalmanFilter& kf = a.pursuit[eye];
  const double r = options_.pursuit_noise_px / focal;
  // Since this filter's last update (frames the loop held back included).
  const double dt = t - a.pursuit_t[eye];
  a.pursuit_t[eye] = t;
  if (!a.pursuing[eye]) {
    kf.init(2, 1, 0, CV_64F);
    cv::setIdentity(kf.measurementMatrix.colRange(0, 1));
    kf.measurementNoiseCov.at<double>(0, 0) = r * r;
    kf.statePost = (cv::Mat_<double>(2, 1) << theta, 0.0);
    kf.errorCovPost = (cv::Mat_<double>(2, 2) << r * r, 0.0, 0.0, 1.0);  // its rate unknown: 1 rad/s
    a.pursuing[eye] = true;
  } else {
    // Constant velocity, a white-noise acceleration of pursuit_accel (rad/s^2) between frames.
    kf.transitionMatrix = (cv::Mat_<double>(2, 2) << 1.0, dt, 0.0, 1.0);
    const double q = options_.pursuit_accel * options_.pursuit_accel;
    kf.processNoiseCov = (cv::Mat_<double>(2, 2) << q * std::pow(dt, 4) / 4, q * std::pow(dt, 3) / 2,
                          q * std::pow(dt, 3) / 2, q * dt * dt);
    kf.predict();
    kf.correct((cv::Mat_<double>(1, 1) << theta));
  }
  return kf.statePost.at<double>(0) + kf.statePost.at<double>(1) * options_.lead_s;
}

std::vector<JointCommand> PartitionedController::update(const Percept& in) {
  if (in.targets.empty() || in.cameras.empty())
    throw std::invalid_argument("the partitioned controller needs a target");
  const size_t cams[2] = {options_.dominant_camera, options_.second_camera};
  if (cams[0] >= in.cameras.size()) throw std::invalid_argument("the partitioned controller needs its dominant camera");
  const Intrinsics& K = in.cameras[cams[0]];
  const double to_tracking = static_cast<double>(options_.tracking_width) / K.width;
  const bool both = options_.binocular == PartitionedOptions::Binocular::both_eyes;
  const bool renewing = options_.renew && options_.predictive;
  Renewals renewals{in.t + options_.latency, {}};
  std::vector<JointCommand> out;
  for (int i = 0; i < 2; ++i) {
    Axis& a = axes_[i];
    // Visual error in tracking pixels, signed so that a positive error asks for a positive joint move: positive
    // pan looks left (image x decreases), positive tilt looks up (image y decreases).
    // A camera's focal length along this axis, in tracking pixels (the predictive pursuit's angles).
    auto focal_of = [&](size_t which) {
      const Intrinsics& k = in.cameras[std::min(cams[which], in.cameras.size() - 1)];
      return (i == 0 ? k.fx : k.fy) * to_tracking;
    };
    auto error_of = [&](size_t which) -> std::optional<double> {
      const size_t eye = cams[which];
      if (eye >= in.targets.size() || eye >= in.cameras.size() || !in.targets[eye].valid) return std::nullopt;
      const Intrinsics& k = in.cameras[eye];
      const double centre = i == 0 ? k.cx : k.cy;
      return -(in.targets[eye].pixel[i] - centre) * to_tracking;
    };
    const auto left_error = error_of(0);
    const std::optional<double> previous_left_error = a.previous_left_error;
    a.previous_left_error = left_error;
    // predictive: an eye (its deviation `ticks` from `from`, `tick` rad each) goes to where the target will be,
    // less where the neck has been sent (the efference copy below keeps that sum as the neck moves); its change.
    auto aim_eye = [&](int eye, std::optional<double> error, const JointName& joint, double from, double& ticks,
                       double tick, double lo, double hi) {
      const double neck = measured(in, a.neck, a.neck0, a.neck_ticks * a.neck_tick);
      const auto aim = pursue(a, eye, error, measured(in, joint, from, ticks * tick) + neck, in.t, focal_of(eye));
      if (!aim) return 0.0;
      const double before = ticks;
      ticks = std::clamp((*aim - a.neck_ticks * a.neck_tick) / tick, lo, hi);
      return ticks - before;
    };
    double m_eye = 0.0;
    if (options_.predictive) {
      m_eye = aim_eye(0, left_error, a.eye, a.eye0, a.eye_ticks, a.eye_tick, a.eye_lo, a.eye_hi);
    } else {
      m_eye = eye_step(a, left_error, a.last_raw, a.last_error);
      a.eye_ticks = std::clamp(a.eye_ticks + m_eye, a.eye_lo, a.eye_hi);  // eq. 7
    }

    double deviation = a.eye_ticks;  // what drives the neck, in left-eye ticks
    double m_drive = m_eye;
    if (both) {
      double m_right = 0.0;
      if (options_.predictive) {
        m_right = aim_eye(1, error_of(1), a.right_eye, a.right0, a.right_ticks, a.right_tick, a.right_lo, a.right_hi);
      } else {
        m_right = eye_step(a, error_of(1), a.last_right_raw, a.last_right_error);
        a.right_ticks = std::clamp(a.right_ticks + m_right, a.right_lo, a.right_hi);
      }
      // Sec. 4.2: the neck follows the mean deviation of both eyes.
      deviation = 0.5 * (a.eye_ticks + a.right_ticks * a.right_tick / a.eye_tick);
      m_drive = 0.5 * (m_eye + m_right * a.right_tick / a.eye_tick);
    }
    if (options_.neck && left_error) {
      const double x = std::abs(deviation) < options_.dead_zone_ticks ? 0.0 : deviation;  // F2
      const double m_neck = a.neck_gains.kp * x + a.neck_gains.kd * m_drive;              // eq. 8
      const double before = a.neck_ticks;
      a.neck_ticks = std::clamp(a.neck_ticks + m_neck, a.neck_lo, a.neck_hi);
      if (options_.neck_compensation) {
        // Changed from the paper (its Sec. 5.2 suggests a VOR-like mechanism for this): an efference copy of the
        // neck's move counter-rotates the eyes at once, so the gaze holds while the neck takes over instead of
        // being dragged past the target until visual feedback catches up (about 5 deg of overshoot otherwise).
        const double shift = (a.neck_ticks - before) * a.neck_tick;
        a.eye_ticks = std::clamp(a.eye_ticks - shift / a.eye_tick, a.eye_lo, a.eye_hi);
        if (both) a.right_ticks = std::clamp(a.right_ticks - shift / a.right_tick, a.right_lo, a.right_hi);
      }
    }

    double right = 0.0;
    if (both) {
      right = a.right0 + a.right_ticks * a.right_tick;
    } else {
      // Conjugate: the right eye copies the left eye's deviation; vergence adds its own offset. It acts only while
      // the left eye holds the target still near its centre: only then does the left image's centre show the
      // target (a target sweeping through the centre leaves the disparity of whatever was behind it).
      const bool still = previous_left_error && left_error && std::abs(*left_error - *previous_left_error) <= 1.0;
      const bool fixated = still && std::abs(*left_error) <= options_.vergence_gate_px;
      if (options_.binocular == PartitionedOptions::Binocular::vergence && in.disparity && i == 0 && fixated) {
        const double d_full = -(*in.disparity)[i] * static_cast<double>(options_.full_width) /
                              in.cameras[std::min(cams[1], in.cameras.size() - 1)].width;
        const double dd = a.last_disparity ? d_full - *a.last_disparity : 0.0;
        a.last_disparity = d_full;
        a.vergence_ticks += options_.vergence.kp * d_full + options_.vergence.kd * dd;
      } else if (i == 0) {
        a.last_disparity.reset();
      }
      right = a.right0 + a.eye_ticks * a.eye_tick + a.vergence_ticks * a.right_tick;
      const double lo = a.right0 + a.right_lo * a.right_tick, hi = a.right0 + a.right_hi * a.right_tick;
      if (right < lo || right > hi) {
        right = std::clamp(right, lo, hi);
        a.vergence_ticks = (right - a.right0 - a.eye_ticks * a.eye_tick) / a.right_tick;
      }
    }
    out.push_back({a.eye, CommandMode::position, a.eye0 + a.eye_ticks * a.eye_tick});
    out.push_back({a.neck, CommandMode::position, a.neck0 + a.neck_ticks * a.neck_tick});
    out.push_back({a.right_eye, CommandMode::position, right});
    if (renewing) {
      // Each eye at its own filter's rate; a conjugate right eye at the left's, as it copies the left's deviation.
      auto renew = [&](int eye, const JointName& joint, double command, double from, double tick, double lo,
                       double hi) {
        const int filter = both ? eye : 0;
        if (!a.pursuing[filter]) return;
        renewals.eyes.push_back({.joint = joint,
                                 .command = command,
                                 .rate = a.pursuit[filter].statePost.at<double>(1),
                                 .lo = from + lo * tick,
                                 .hi = from + hi * tick});
      };
      renew(0, a.eye, a.eye0 + a.eye_ticks * a.eye_tick, a.eye0, a.eye_tick, a.eye_lo, a.eye_hi);
      renew(1, a.right_eye, right, a.right0, a.right_tick, a.right_lo, a.right_hi);
    }
  }
  if (renewing) next_renewals_.push(renewals.due, std::move(renewals));
  return out;
}

std::vector<JointCommand> PartitionedController::between_frames(double t) {
  for (auto& arrived : next_renewals_.pop_due(t)) renewals_ = std::move(arrived);  // frame commands at the joints
  std::vector<JointCommand> out;
  if (!renewals_) return out;
  const double since = t - renewals_->due;
  if (since <= 0.0 || since > 1.5 * options_.frame_period) return out;  // no frame since: the eyes hold
  for (const auto& r : renewals_->eyes)
    out.push_back({r.joint, CommandMode::position, std::clamp(r.command + r.rate * since, r.lo, r.hi)});
  return out;
}

}  // namespace gazelab
