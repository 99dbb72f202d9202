#pragma once
// Scores a tracker against ground truth (OTB-style): centre-error statistics, precision at thresholds, lost frames.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace gazelab {

struct TrackingScore {
  size_t frames = 0;  // frames with the target in view
  size_t lost = 0;    // of those, frames without an estimate
  double mean = 0.0;  // centre error over frames with an estimate, pixels
  double median = 0.0;
  double p95 = 0.0;
  double precision_2 = 0.0;  // share of in-view frames with error <= 2 px (lost frames count as misses)
  double precision_5 = 0.0;
  double precision_10 = 0.0;
};

// estimate and truth per frame; truth none = target not in view (the frame is not scored).
TrackingScore score_tracking(const std::vector<std::optional<Eigen::Vector2d>>& estimate,
                             const std::vector<std::optional<Eigen::Vector2d>>& truth);

}  // namespace gazelab
