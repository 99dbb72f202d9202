#include <algorithm>
#include <cmath>

#include "gazelab/scenario/components.hpp"
#include "loop_parts.hpp"

namespace gazelab::detail {

void StageClock::lap(const char* stage) {
  const auto now = std::chrono::steady_clock::now();
  auto it = std::find_if(totals_.begin(), totals_.end(), [&](const auto& e) { return e.first == stage; });
  if (it == totals_.end()) {
    it = totals_.insert(totals_.end(), {stage, 0.0});
    laps_.emplace_back();
  }
  const double seconds = std::chrono::duration<double>(now - last_).count();
  it->second += seconds;
  laps_[it - totals_.begin()].push_back(static_cast<float>(seconds));
  last_ = now;
}

std::vector<std::pair<std::string, double>> StageClock::p95() const {
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < totals_.size(); ++i) {
    std::vector<float> v = laps_[i];
    const auto k = v.begin() + static_cast<long>(0.95 * double(v.size() - 1));
    std::nth_element(v.begin(), k, v.end());
    out.emplace_back(totals_[i].first, *k);
  }
  return out;
}

Perception::Perception(const Scenario& s, size_t cameras, int width, int height) : dominant_(s.head.dominant_index()) {
  trackers_.resize(cameras);
  for (size_t c = 0; c < cameras; ++c)
    if (c == dominant_ || tracks_every_camera(s.tracker))
      trackers_[c] = make_tracker(
          s.tracker, {.camera = c, .width = width, .height = height, .seed = s.seed, .spec = &s.head.cameras[c]});
  for (size_t c = 0; c < cameras && !second_; ++c)
    if (c != dominant_) second_ = c;
  if (controller_wants_disparity(s.controller) && second_) vergence_.emplace();
}

void Perception::add_columns(Columns& columns) const {
  const Tracker& lead = *trackers_[dominant_];
  const size_t n = lead.diagnostic_names().size();
  columns.add(lead.diagnostic_names(), [&lead, n](std::vector<double>& out) {
    auto values = lead.diagnostics();
    values.resize(n, std::nan(""));
    out.insert(out.end(), values.begin(), values.end());
  });
  columns.add({"vergence_disp_x", "vergence_disp_y"}, [this](std::vector<double>& out) {
    out.push_back(disparity_ ? disparity_->x() : std::nan(""));
    out.push_back(disparity_ ? disparity_->y() : std::nan(""));
  });
}

bool Perception::reads_image(size_t c) const {
  if (c < trackers_.size() && trackers_[c] && trackers_[c]->reads_images()) return true;
  return vergence_ && (c == dominant_ || c == second_);
}

void Perception::see(const std::vector<Frame>& images, const std::vector<bool>& fresh, StageClock& clock) {
  targets_.resize(trackers_.size());
  const Tracker& lead = *trackers_[dominant_];
  if (fresh[dominant_]) targets_[dominant_] = trackers_[dominant_]->track(images[dominant_]);
  for (size_t c = 0; c < trackers_.size() && c < images.size(); ++c) {
    if (c == dominant_ || !trackers_[c] || !fresh[c]) continue;  // (cameras without a source: c >= images)
    trackers_[c]->follow_lead(lead);
    targets_[c] = trackers_[c]->track(images[c]);
  }
  clock.lap("track");
  disparity_.reset();
  // Disparity compares two images of one instant.
  if (vergence_ && *second_ < images.size() && fresh[dominant_] && fresh[*second_])
    disparity_ = vergence_->disparity(images[dominant_].image, images[*second_].image);
  clock.lap("vergence");
}

void Perception::head_still(bool still) {
  for (auto& t : trackers_)
    if (t) t->set_head_still(still);
}

void Perception::estimates(LogRow& row) const {
  row.estimate.clear();
  for (const auto& t : targets_) row.estimate.push_back(t.valid ? std::optional(t.pixel) : std::nullopt);
}

}  // namespace gazelab::detail
