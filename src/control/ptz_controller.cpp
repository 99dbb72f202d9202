#include "gazelab/control/ptz_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gazelab/core/units.hpp"
#include "gazelab/vision/stereo.hpp"

namespace gazelab {
namespace {

// The target's direction seen from a camera as the pan and tilt that would centre it (rad): positive pan turns the
// view left, positive tilt up.
std::array<double, 2> angles_of(const Eigen::Vector3d& p_camera) {
  return {std::atan2(-p_camera.x(), p_camera.z()), std::atan2(-p_camera.y(), std::hypot(p_camera.x(), p_camera.z()))};
}

// Eqs. 3-6 on images rectified by the cameras' rotations: both pixels' rays turned into a frame whose x runs along
// the baseline and whose z is the rig's forward direction (the reference camera at rest), reprojected with the left
// camera's focal length; the point comes back in world coordinates.
std::optional<Eigen::Vector3d> rectified_point(const CameraPose& pl, const Intrinsics& Kl, const Eigen::Vector2d& xl,
                                               const CameraPose& pr, const Intrinsics& Kr, const Eigen::Vector2d& xr,
                                               const Eigen::Vector3d& forward) {
  const Eigen::Vector3d base = pr.position - pl.position;
  const Eigen::Vector3d x = base.normalized();
  const Eigen::Vector3d z = (forward - forward.dot(x) * x).normalized();
  Eigen::Matrix3d R;
  R << x, z.cross(x), z;
  auto rectify = [&](const CameraPose& p, const Intrinsics& K, const Eigen::Vector2d& px) -> Eigen::Vector2d {
    const Eigen::Vector3d d = R.transpose() * (p.rotation * K.ray(px));
    return {Kl.cx + Kl.fx * d.x() / d.z(), Kl.cy + Kl.fy * d.y() / d.z()};
  };
  const auto p = triangulate_parallel(rectify(pl, Kl, xl), Kl, rectify(pr, Kr, xr), Kl, base.norm());
  if (!p) return std::nullopt;
  return pl.position + R * *p;
}

double position_of(const std::vector<JointState>& joints, const JointName& j, double fallback) {
  for (const auto& st : joints)
    if (st.joint == j) return st.position;
  return fallback;
}

constexpr size_t kFixed = 16;     // diagnostics before the per-camera ones
constexpr size_t kPerCamera = 3;  // its reference's pan and tilt, and whether its command was held

}  // namespace

PtzController::PtzController(PtzOptions options, std::vector<Camera> cameras, Poses poses, CameraPose rig,
                             double dc_gain, PtzStability stability)
    : options_(options),
      cameras_(std::move(cameras)),
      poses_(std::move(poses)),
      rig_(rig),
      dc_gain_(options.dc_gain > 0 ? options.dc_gain : dc_gain),
      stability_(stability),
      last_direction_(cameras_.size()),
      zoom_(cameras_.size(), std::nan("")),
      last_(cameras_.size()),
      commanded_at_(cameras_.size(), std::nan("")) {
  diagnostics_.assign(diagnostic_names().size(), std::nan(""));
}

std::vector<JointName> PtzController::required_joints() const {
  std::vector<JointName> out;
  for (const auto& c : cameras_) {
    out.push_back(c.pan);
    out.push_back(c.tilt);
    if (options_.zoom_hold && c.zoom) out.push_back(*c.zoom);
  }
  return out;
}

std::vector<std::string> PtzController::diagnostic_names() const {
  std::vector<std::string> n{"nose_est_x",   "nose_est_y", "nose_est_z", "nose_par_x",       "nose_par_y",
                             "nose_par_z",   "nose_gen_x", "nose_gen_y", "nose_gen_z",       "stereo_ray_gap",
                             "kc",           "kc_lower",   "kc_upper",   "kc_lower_sampled", "kc_upper_sampled",
                             "plant_dc_gain"};
  for (const auto& c : cameras_) {
    n.push_back(c.prefix + "_ref_pan_deg");
    n.push_back(c.prefix + "_ref_tilt_deg");
    n.push_back(c.prefix + "_held");
  }
  return n;
}

std::vector<JointCommand> PtzController::update(const Percept& in) {
  const std::vector<CameraPose> poses = poses_(in.joints);
  const double nan = std::nan("");
  std::fill(diagnostics_.begin(), diagnostics_.end(), nan);
  diagnostics_[10] = options_.kc;
  diagnostics_[11] = stability_.lower;
  diagnostics_[12] = stability_.upper;
  diagnostics_[13] = stability_.lower_sampled;
  diagnostics_[14] = stability_.upper_sampled;
  diagnostics_[15] = dc_gain_;

  auto sees = [&](const Camera& c) {
    return c.index < in.targets.size() && c.index < in.cameras.size() && in.targets[c.index].valid;
  };
  // The target point in 3-D from both cameras: eqs. 3-6 on the raw pixels (parallel), on rectified ones, and the two
  // rays (general); the raw and the general form are logged beside the one used.
  std::optional<Eigen::Vector3d> point;
  if (cameras_.size() >= 2 && sees(cameras_[0]) && sees(cameras_[1])) {
    const Camera& l = cameras_[0];
    const Camera& r = cameras_[1];
    const CameraPose& pl = poses[l.index];
    const CameraPose& pr = poses[r.index];
    const auto& Kl = in.cameras[l.index];
    const auto& Kr = in.cameras[r.index];
    const Eigen::Vector2d xl = in.targets[l.index].pixel, xr = in.targets[r.index].pixel;
    std::optional<Eigen::Vector3d> parallel, general;
    if (auto p = triangulate_parallel(xl, Kl, xr, Kr, (pr.position - pl.position).norm())) parallel = pl.to_world(*p);
    const auto rectified = rectified_point(pl, Kl, xl, pr, Kr, xr, rig_.rotation.col(2));
    if (const Triangulation g = triangulate({pl.position, pl.rotation, Kl}, xl, {pr.position, pr.rotation, Kr}, xr);
        g.ok()) {
      general = g.point;
      diagnostics_[9] = g.ray_distance;
    }
    for (int i = 0; i < 3; ++i) {
      if (parallel) diagnostics_[3 + i] = rig_.to_camera(*parallel)[i];
      if (general) diagnostics_[6 + i] = rig_.to_camera(*general)[i];
    }
    switch (options_.triangulation) {
      case PtzOptions::Triangulation::parallel:
        point = parallel;
        break;
      case PtzOptions::Triangulation::rectified:
        point = rectified;
        break;
      case PtzOptions::Triangulation::general:
        point = general;
        break;
    }
    if (point)
      for (int i = 0; i < 3; ++i) diagnostics_[i] = rig_.to_camera(*point)[i];
  }

  std::vector<JointCommand> out;
  const double pan_lo = deg2rad(options_.pan_range_deg[0]), pan_hi = deg2rad(options_.pan_range_deg[1]);
  const double tilt_lo = deg2rad(options_.tilt_range_deg[0]), tilt_hi = deg2rad(options_.tilt_range_deg[1]);
  for (size_t i = 0; i < cameras_.size(); ++i) {
    const Camera& c = cameras_[i];
    const double q_pan = position_of(in.joints, c.pan, 0.0), q_tilt = position_of(in.joints, c.tilt, 0.0);
    // The error of eq. 7 seen from this camera: the reference on its principal ray at the point's distance minus
    // the point, as the pan and tilt that close it.
    std::optional<std::array<double, 2>> e;
    if (point) {
      e = angles_of(poses[c.index].to_camera(*point));
    } else if (options_.monocular_fallback && sees(c)) {
      const Intrinsics& K = in.cameras[c.index];
      e = angles_of(K.ray(in.targets[c.index].pixel));
    }
    if (!e) {
      last_direction_[i].reset();
      // A miss: the last command again (the hold), until it is hold_s old.
      const bool hold = !last_[i].empty() && in.t - commanded_at_[i] <= options_.hold_s + 1e-9;
      if (hold) {
        diagnostics_[kFixed + kPerCamera * i + 2] = 1.0;  // (nan: nothing sent)
        out.insert(out.end(), last_[i].begin(), last_[i].end());
      }
      continue;
    }
    // Where the target is, as this camera's pan and tilt; extrapolated over the horizon; held in the ranges.
    std::array<double, 2> ref{q_pan + (*e)[0], q_tilt + (*e)[1]};
    const std::array<double, 2> seen = ref;
    if (options_.predict_s > 0 && last_direction_[i] && in.dt > 0)
      for (int a = 0; a < 2; ++a) ref[a] += (ref[a] - (*last_direction_[i])[a]) / in.dt * options_.predict_s;
    last_direction_[i] = seen;
    ref[0] = std::clamp(ref[0], pan_lo, pan_hi);
    ref[1] = std::clamp(ref[1], tilt_lo, tilt_hi);
    diagnostics_[kFixed + kPerCamera * i] = rad2deg(ref[0]);
    diagnostics_[kFixed + kPerCamera * i + 1] = rad2deg(ref[1]);
    diagnostics_[kFixed + kPerCamera * i + 2] = 0.0;
    const std::array<double, 2> q{q_pan, q_tilt};
    std::array<double, 2> u{};
    for (int a = 0; a < 2; ++a) {
      const double err = ref[a] - q[a];
      switch (options_.law) {
        case PtzOptions::Law::automatic:  // resolved when it is built
        case PtzOptions::Law::plant_input:
          u[a] = options_.kc * err;
          break;
        case PtzOptions::Law::increment:
          u[a] = q[a] + options_.kc * err;
          break;
        case PtzOptions::Law::absolute:
          u[a] = ref[a] / dc_gain_;
          break;
      }
    }
    const bool speed = options_.speed_deg_s > 0;
    const CommandMode mode = speed ? CommandMode::position_speed : CommandMode::position;
    const double v = deg2rad(options_.speed_deg_s);
    commanded_at_[i] = in.t;
    last_[i] = {{c.pan, mode, u[0], speed ? v : 0.0}, {c.tilt, mode, u[1], speed ? v : 0.0}};
    out.insert(out.end(), last_[i].begin(), last_[i].end());
  }

  // The zoom hold: each camera's zoom keeps its face at a fraction of the image height, closing a share of the
  // (logarithmic) size error a frame; the face's size comes from the tracker.
  if (options_.zoom_hold)
    for (size_t i = 0; i < cameras_.size(); ++i) {
      const Camera& c = cameras_[i];
      if (!c.zoom || c.zoom_ratio <= 1.0) continue;
      if (std::isnan(zoom_[i]) || options_.zoom_from_position) zoom_[i] = position_of(in.joints, *c.zoom, 0.0);
      if (!sees(c) || in.targets[c.index].size_px <= 0) continue;
      const double ratio = options_.face_fraction * c.image_height / in.targets[c.index].size_px;
      if (std::abs(ratio - 1.0) < options_.zoom_dead_band) continue;
      zoom_[i] = std::clamp(zoom_[i] + options_.zoom_gain * std::log(ratio) / std::log(c.zoom_ratio),
                            options_.zoom_range[0], options_.zoom_range[1]);
      out.push_back({*c.zoom, CommandMode::position, zoom_[i], 0.0});
    }
  return out;
}

}  // namespace gazelab
