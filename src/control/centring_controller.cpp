#include "gazelab/control/centring_controller.hpp"

#include <cmath>
#include <numbers>

namespace gazelab {

CentringController::CentringController(CentringOptions options, size_t camera, JointName pan, JointName tilt,
                                       double pan0, double tilt0)
    : options_(options), camera_(camera), pan_(std::move(pan)), tilt_(std::move(tilt)), pan_ref_(pan0), tilt_ref_(tilt0) {}

std::vector<JointCommand> CentringController::update(const Percept& in) {
  double e_pan = 0.0, e_tilt = 0.0;
  if (camera_ < in.targets.size() && camera_ < in.cameras.size() && in.targets[camera_].valid) {
    const Intrinsics& K = in.cameras[camera_];
    const Eigen::Vector2d& p = in.targets[camera_].pixel;
    // Positive pan turns the view left (the target moves right in the image), positive tilt turns it up.
    e_pan = -std::atan2(p.x() - K.cx, K.fx);
    e_tilt = -std::atan2(p.y() - K.cy, K.fy);
    const double dead = options_.dead_zone_deg * std::numbers::pi / 180.0;
    if (std::hypot(e_pan, e_tilt) < dead) e_pan = e_tilt = 0.0;
  }
  if (options_.mode == CentringOptions::Mode::velocity)
    return {{pan_, CommandMode::velocity, options_.gain * e_pan}, {tilt_, CommandMode::velocity, options_.gain * e_tilt}};
  // The reference starts from where the joints are, so a clamped or slow joint does not wind the reference up.
  for (const auto& s : in.joints) {
    if (s.joint == pan_) pan_ref_ = s.position;
    if (s.joint == tilt_) tilt_ref_ = s.position;
  }
  const double step = std::min(1.0, options_.gain * in.dt);
  pan_ref_ += step * e_pan;
  tilt_ref_ += step * e_tilt;
  return {{pan_, CommandMode::position, pan_ref_}, {tilt_, CommandMode::position, tilt_ref_}};
}

}  // namespace gazelab
