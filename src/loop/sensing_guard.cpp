#include "sensing_guard.hpp"

#include <cmath>
#include <cstdio>

#include "gazelab/core/units.hpp"

namespace gazelab::detail {
namespace {

const char* kind_name(SensingFault::Kind k) {
  switch (k) {
    case SensingFault::Kind::freeze:
      return "freeze";
    case SensingFault::Kind::stop:
      return "stop";
    case SensingFault::Kind::nan:
      return "nan";
  }
  return "?";
}

bool finite(const Target& t) {
  return std::isfinite(t.pixel.x()) && std::isfinite(t.pixel.y()) && std::isfinite(t.confidence) &&
         std::isfinite(t.size_px);
}

}  // namespace

SensingGuard::SensingGuard(const Scenario& s)
    : s_(s),
      guard_(s.sensing_guard),
      dominant_(s.head.dominant_index()),
      last_(s.head.cameras.size()),
      missing_(s.head.cameras.size(), false),
      last_t_(s.head.cameras.size(), -1e300) {
  for (const auto& f : s.faults) {
    size_t c = dominant_;
    for (size_t i = 0; i < s.head.cameras.size(); ++i)
      if (s.head.cameras[i].name == f.camera) c = i;
    fault_camera_.push_back(c);
    fault_hits_.push_back(0);
  }
}

void SensingGuard::cameras(std::vector<Frame>& images, std::vector<bool>& fresh, double t,
                           const std::vector<bool>& rendered) {
  hold_ = false;
  std::fill(missing_.begin(), missing_.end(), false);
  for (size_t i = 0; i < s_.faults.size(); ++i) {
    const SensingFault& f = s_.faults[i];
    const size_t c = fault_camera_[i];
    if (f.kind == SensingFault::Kind::nan || c >= images.size() || !fresh[c]) continue;
    if (!active(f, t)) {
      if (t < f.at)
        last_[c] = Frame{images[c].t, images[c].camera, images[c].image.clone(),
                         images[c].K, images[c].truth,  images[c].pose};  // what it will hand over again
      continue;
    }
    if (!last_[c]) continue;  // a fault from the first frame: nothing to repeat
    ++fault_hits_[i];
    images[c] = *last_[c];  // frozen, or (stopped) kept for the video while nothing comes
    if (f.kind == SensingFault::Kind::stop) missing_[c] = true;
  }
  for (size_t c = 0; c < images.size() && c < fresh.size(); ++c) {
    if (!fresh[c]) continue;  // not due
    bool bad = false;
    const bool imaged = c >= rendered.size() || rendered[c];
    if (missing_[c] || (imaged && images[c].image.empty())) {
      ++missing_frames_;
      bad = true;
    } else if (images[c].t <= last_t_[c] + 1e-9) {
      ++stale_;
      bad = true;
    } else {
      last_t_[c] = images[c].t;
    }
    if (!bad) continue;
    if (c == dominant_) hold_ = true;
    if (guard_) fresh[c] = false;
  }
}

void SensingGuard::targets(std::vector<Target>& targets, double t) {
  for (size_t i = 0; i < s_.faults.size(); ++i) {
    const SensingFault& f = s_.faults[i];
    const size_t c = fault_camera_[i];
    if (f.kind != SensingFault::Kind::nan || c >= targets.size() || !active(f, t)) continue;
    ++fault_hits_[i];
    targets[c].valid = true;
    targets[c].pixel = Eigen::Vector2d::Constant(std::nan(""));
  }
  for (size_t c = 0; c < targets.size(); ++c) {
    if (!targets[c].valid || finite(targets[c])) continue;
    ++nan_;
    if (c == dominant_) hold_ = true;
    if (guard_) targets[c] = Target{};
  }
}

Eigen::Vector3d SensingGuard::gyro(const Eigen::Vector3d& sample, double t, double rate, double noise) {
  Eigen::Vector3d w = sample;
  if (s_.gyro.spike_at >= 0 && spike_hits_ == 0 && t >= s_.gyro.spike_at - 1e-9) {
    w += Eigen::Vector3d::Constant(deg2rad(s_.gyro.spike_deg_s));
    ++spike_hits_;
  }
  // A sensor with noise never reads the same twice: a repeat is a stalled one.
  if (noise > 0 && gyro_raw_ && w == *gyro_raw_) ++gyro_repeated_;
  gyro_raw_ = w;
  if (!gyro_good_) return *(gyro_good_ = w);
  const double bound = deg2rad(s_.gyro.max_accel_deg_s2) / rate + 8.0 * std::sqrt(2.0) * noise;
  // Three in a row past the bound: the head really turned that fast; the guard takes the new level.
  if ((w - *gyro_good_).cwiseAbs().maxCoeff() > bound && rejected_in_row_ < 3) {
    ++gyro_spikes_;
    ++rejected_in_row_;
    return guard_ ? *gyro_good_ : w;
  }
  rejected_in_row_ = 0;
  return *(gyro_good_ = w);
}

nlohmann::ordered_json SensingGuard::report() const {
  nlohmann::ordered_json j;
  j["guard"] = guard_;
  j["faults"] = nlohmann::ordered_json::array();
  char what[160];
  for (size_t i = 0; i < s_.faults.size(); ++i) {
    const SensingFault& f = s_.faults[i];
    const std::string& camera = s_.head.cameras[fault_camera_[i]].name;
    std::snprintf(what, sizeof what, "%s %s %g s from %g s", kind_name(f.kind),
                  f.kind == SensingFault::Kind::nan ? ("the tracker of " + camera).c_str() : camera.c_str(), f.seconds,
                  f.at);
    j["faults"].push_back({{"fault", kind_name(f.kind)},
                           {"camera", camera},
                           {"at", f.at},
                           {"seconds", f.seconds},
                           {"what", what},
                           {"frames_hit", fault_hits_[i]}});
  }
  if (s_.gyro.spike_at >= 0)
    j["gyro_spike"] = {{"at", s_.gyro.spike_at}, {"deg_s", s_.gyro.spike_deg_s}, {"samples_hit", spike_hits_}};
  j["detected"] = {{"stale_frames", stale_},
                   {"missing_frames", missing_frames_},
                   {"nan_estimates", nan_},
                   {"gyro_spikes", gyro_spikes_},
                   {"gyro_repeated_samples", gyro_repeated_},
                   {"gyro_missing_samples", gyro_missing_}};
  j["held_frames"] = held_frames_;
  return j;
}

}  // namespace gazelab::detail
