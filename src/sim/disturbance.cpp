#include "gazelab/sim/disturbance.hpp"

#include <algorithm>
#include <cmath>

namespace gazelab {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Minimum-jerk share of a move done after a fraction u of its time, and its derivative.
double min_jerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}
double min_jerk_rate(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  return 30.0 * u * u * (1.0 - u) * (1.0 - u);
}

}  // namespace

double DisturbanceSpec::angle(double t) const {
  double q = 0.0;
  for (const auto& s : sines)
    if (t >= s.start && t < s.stop) q += s.amplitude * std::sin(kTwoPi * s.frequency * (t - s.start));
  double from = 0.0;
  for (const auto& s : steps) {
    q += (s.angle - from) * min_jerk((t - s.t) / step_time);
    from = s.angle;
  }
  return q;
}

double DisturbanceSpec::rate(double t) const {
  double v = 0.0;
  for (const auto& s : sines)
    if (t >= s.start && t < s.stop)
      v += s.amplitude * kTwoPi * s.frequency * std::cos(kTwoPi * s.frequency * (t - s.start));
  double from = 0.0;
  for (const auto& s : steps) {
    v += (s.angle - from) * min_jerk_rate((t - s.t) / step_time) / step_time;
    from = s.angle;
  }
  return v;
}

}  // namespace gazelab
