#include "gazelab/report/tracking_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gazelab {
namespace {

// Linear-interpolated percentile of sorted values (q in 0..1), as numpy's default.
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::nan("");
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

TrackingScore score_tracking(const std::vector<std::optional<Eigen::Vector2d>>& estimate,
                             const std::vector<std::optional<Eigen::Vector2d>>& truth) {
  if (estimate.size() != truth.size()) throw std::invalid_argument("estimate and truth differ in length");
  TrackingScore s;
  std::vector<double> errors;
  size_t p2 = 0, p5 = 0, p10 = 0;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (!truth[k]) continue;
    ++s.frames;
    if (!estimate[k]) {
      ++s.lost;
      continue;
    }
    const double e = (*estimate[k] - *truth[k]).norm();
    errors.push_back(e);
    p2 += e <= 2.0;
    p5 += e <= 5.0;
    p10 += e <= 10.0;
  }
  std::sort(errors.begin(), errors.end());
  double sum = 0;
  for (double e : errors) sum += e;
  s.mean = errors.empty() ? std::nan("") : sum / static_cast<double>(errors.size());
  s.median = percentile(errors, 0.5);
  s.p95 = percentile(errors, 0.95);
  const double n = std::max<double>(1.0, static_cast<double>(s.frames));
  s.precision_2 = static_cast<double>(p2) / n;
  s.precision_5 = static_cast<double>(p5) / n;
  s.precision_10 = static_cast<double>(p10) / n;
  return s;
}

}  // namespace gazelab
