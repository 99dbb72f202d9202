#include "gazelab/control/centring_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gazelab {

CentringController::CentringController(CentringOptions options, size_t camera, JointName pan, JointName tilt,
                                       double pan0, double tilt0, Range pan_range, Range tilt_range)
    : options_(options),
      camera_(camera),
      pan_(std::move(pan)),
      tilt_(std::move(tilt)),
      pan_ref_(pan0),
      tilt_ref_(tilt0),
      pan_range_(pan_range),
      tilt_range_(tilt_range) {}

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
    return {{pan_, CommandMode::velocity, options_.gain * e_pan},
            {tilt_, CommandMode::velocity, options_.gain * e_tilt}};
  // The reference integrates the error (so it walks through the actuator's quantisation instead of stalling one
  // tick short) and stays inside the joints' range (so a joint at its limit does not wind it up).
  const double step = std::min(1.0, options_.gain * in.dt);
  pan_ref_ = std::clamp(pan_ref_ + step * e_pan, pan_range_.first, pan_range_.second);
  tilt_ref_ = std::clamp(tilt_ref_ + step * e_tilt, tilt_range_.first, tilt_range_.second);
  return {{pan_, CommandMode::position, pan_ref_}, {tilt_, CommandMode::position, tilt_ref_}};
}

}  // namespace gazelab
