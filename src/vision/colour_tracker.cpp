#include "gazelab/vision/colour_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gazelab {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Bhattacharyya distance of two histograms that sum to 1 (1 when either is empty).
double bhattacharyya(const cv::Mat& p, const cv::Mat& q) {
  double bc = 0.0;
  for (int i = 0; i < p.rows * p.cols; ++i) bc += std::sqrt(double(p.ptr<float>(0)[i]) * q.ptr<float>(0)[i]);
  return std::sqrt(std::max(0.0, 1.0 - bc));
}

void normalise(cv::Mat& h) {
  const double s = cv::sum(h)[0];
  if (s > 0.0) h /= s;
}

}  // namespace

ColourTracker::ColourTracker(ColourTrackerOptions options) : options_(options) {
  if (options_.hue_bins < 1 || options_.sat_bins < 1) throw std::invalid_argument("colour tracker: bins must be >= 1");
  if (!options_.logpolar && options_.width < 1) throw std::invalid_argument("colour tracker: width must be >= 1");
  if (options_.background_rate <= 0.0 || options_.background_rate > 1.0)
    throw std::invalid_argument("colour tracker: background_rate must be in (0, 1]");
  moving_ = cv::Mat::zeros(options_.hue_bins, options_.sat_bins, CV_32F);
  object_ = moving_.clone();
  background_ = moving_.clone();
  region_ = cv::Mat::zeros(options_.hue_bins, options_.sat_bins, CV_8U);
}

double ColourTracker::hue_of(const cv::Vec3b& bgr) {
  const double b = bgr[0], g = bgr[1], r = bgr[2];
  const double h = std::atan2(std::sqrt(3.0) * (g - b), (r - g) + (r - b)) * kRadToDeg;  // eq. 3
  return h < 0.0 ? h + 360.0 : h;
}

double ColourTracker::saturation_of(const cv::Vec3b& bgr, ColourTrackerOptions::Saturation reading) {
  const double sum = double(bgr[0]) + bgr[1] + bgr[2];
  if (sum <= 0.0) return 0.0;
  const double m = std::min({bgr[0], bgr[1], bgr[2]});
  return reading == ColourTrackerOptions::printed ? 1.0 - m / sum : 1.0 - 3.0 * m / sum;  // eq. 4 / HSI
}

void ColourTracker::set_head_still(bool still) {
  // A moving head changes every pixel: differences across the movement mean nothing, so bootstrapping restarts its
  // differencing from the first still frame.
  if (!still) {
    previous_grey_.release();
    still_frames_ = 0;
  }
  head_still_ = still;
}

std::vector<std::string> ColourTracker::diagnostic_names() const {
  return {"colour_distance", "colour_pixels", "colour_state"};
}

std::vector<double> ColourTracker::diagnostics() const { return {distance_, double(pixels_), double(state_)}; }

std::vector<std::pair<std::string, cv::Mat>> ColourTracker::maps() const {
  if (working_.empty()) return {};
  const cv::Mat mask = segmented_.clone();
  if (!sampler_) return {{"working", working_.clone()}, {"segmented", mask}};
  std::vector<std::pair<std::string, cv::Mat>> out{{"cortical", working_.clone()},
                                                   {"retina", sampler_->to_cartesian(working_)}};
  if (!mask.empty())
    out.insert(out.end(), {{"segmented (cortical)", mask}, {"segmented", sampler_->to_cartesian(mask)}});
  return out;
}

void ColourTracker::prepare(const cv::Mat& image) {
  if (image.type() != CV_8UC3) throw std::invalid_argument("colour tracker: expected a BGR 8-bit image");
  if (image.size() != frame_size_) {
    frame_size_ = image.size();
    previous_grey_.release();
    position_.clear();
    weight_.clear();
    if (options_.logpolar) {
      sampler_ = std::make_unique<LogPolarSampler>(image.cols, image.rows, options_.sampler);
      for (int r = 0; r < sampler_->rings(); ++r)
        for (int s = 0; s < sampler_->sectors(); ++s) {
          position_.push_back(sampler_->cell_centre(r, s));
          weight_.push_back(sampler_->cell_area(r, s));
        }
    } else {
      const int w = options_.width;
      const int h = std::max(1, static_cast<int>(std::lround(double(w) * image.rows / image.cols)));
      const double kx = double(image.cols) / w, ky = double(image.rows) / h;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          position_.emplace_back((x + 0.5) * kx - 0.5, (y + 0.5) * ky - 0.5);
          weight_.push_back(1.0);
        }
      working_.create(h, w, CV_8UC3);
    }
  }
  if (options_.logpolar)
    sampler_->to_cortical(image, working_);
  else
    cv::resize(image, working_, working_.size(), 0, 0, cv::INTER_AREA);
}

void ColourTracker::bin_pixels() {
  const int n = working_.rows * working_.cols;
  bins_.resize(n);
  grey_.create(working_.size(), CV_8U);
  const cv::Vec3b* p = working_.ptr<cv::Vec3b>(0);  // both working images are continuous
  uchar* g = grey_.ptr<uchar>(0);
  const double min_sum = 3.0 * options_.min_intensity;
  const bool printed = options_.saturation == ColourTrackerOptions::printed;
  for (int i = 0; i < n; ++i) {
    const int b = p[i][0], gr = p[i][1], r = p[i][2];
    const int sum = b + gr + r;
    g[i] = static_cast<uchar>((sum + 1) / 3);
    const int m = std::min({b, gr, r});
    const double s_hsi = sum > 0 ? 1.0 - 3.0 * m / sum : 0.0;
    if (sum < min_sum || s_hsi < options_.min_saturation) {
      bins_[i] = -1;
      continue;
    }
    const double s = printed ? 1.0 - double(m) / sum : s_hsi;
    double h = std::atan2(std::sqrt(3.0) * (gr - b), double((r - gr) + (r - b))) * kRadToDeg;
    if (h < 0.0) h += 360.0;
    const int hb = std::min(options_.hue_bins - 1, static_cast<int>(h * options_.hue_bins / 360.0));
    const int sb = std::min(options_.sat_bins - 1, static_cast<int>(s * options_.sat_bins));
    bins_[i] = hb * options_.sat_bins + sb;
  }
}

void ColourTracker::bootstrap() {
  const int n = static_cast<int>(bins_.size());
  ++still_frames_;
  cv::Mat still_hist = cv::Mat::zeros(options_.hue_bins, options_.sat_bins, CV_32F);
  float* bg = still_hist.ptr<float>(0);
  if (previous_grey_.empty()) {
    // No previous still frame: nothing is known to move; the first frame seeds the background.
    if (background_seen_) return;
    for (int i = 0; i < n; ++i)
      if (bins_[i] >= 0) bg[bins_[i]] += 1.0f;
  } else {
    float* mv = moving_.ptr<float>(0);
    const uchar* g = grey_.ptr<uchar>(0);
    const uchar* g0 = previous_grey_.ptr<uchar>(0);
    // An object set aside (a guess that failed) is left out of what moves for a while: the pixels of its colours in
    // this frame or the last (what it covers and what it uncovers), and their edges (one working pixel, where its
    // colour blends with the background's), so the guess looks elsewhere.
    const uchar* aside = nullptr;
    if (uninteresting_left_ > 0 && !uninteresting_.empty()) {
      aside_.create(working_.size(), CV_8U);
      uchar* a = aside_.ptr<uchar>(0);
      const uchar* colours = uninteresting_.ptr<uchar>(0);
      const auto of_it = [&](int b) { return b >= 0 && colours[b]; };
      for (int i = 0; i < n; ++i) a[i] = of_it(bins_[i]) || of_it(previous_bins_[i]) ? 255 : 0;
      cv::dilate(aside_, aside_, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
      aside = a;
    }
    for (int i = 0; i < n; ++i) {
      if (bins_[i] < 0) continue;
      if (std::abs(int(g[i]) - int(g0[i])) > options_.motion_threshold) {
        if (aside && aside[i]) continue;
        mv[bins_[i]] += 1.0f;
        ++moving_seen_;
      } else {
        bg[bins_[i]] += 1.0f;
      }
    }
  }
  normalise(still_hist);
  if (!background_seen_)
    background_ = still_hist;
  else if (cv::sum(still_hist)[0] > 0.0)
    background_ = (1.0 - options_.background_rate) * background_ + options_.background_rate * still_hist;
  background_seen_ = true;
  update_model();
}

void ColourTracker::update_model() {
  // Region growing from the peak bin over 8-neighbours (hue wraps) holding at least region_fraction of the peak.
  region_.setTo(0);
  object_.setTo(0);
  distance_ = 0.0;
  cv::Point peak;
  double peak_value = 0.0;
  cv::minMaxLoc(moving_, nullptr, &peak_value, nullptr, &peak);
  if (peak_value <= 0.0) return;
  const float least = static_cast<float>(options_.region_fraction * peak_value);
  std::vector<cv::Point> stack{peak};  // x = saturation bin, y = hue bin
  region_.at<uchar>(peak) = 1;
  while (!stack.empty()) {
    const cv::Point c = stack.back();
    stack.pop_back();
    for (int dh = -1; dh <= 1; ++dh)
      for (int ds = -1; ds <= 1; ++ds) {
        const int h = (c.y + dh + options_.hue_bins) % options_.hue_bins, s = c.x + ds;
        if (s < 0 || s >= options_.sat_bins || region_.at<uchar>(h, s) || moving_.at<float>(h, s) < least) continue;
        region_.at<uchar>(h, s) = 1;
        stack.emplace_back(s, h);
      }
  }
  moving_.copyTo(object_, region_);
  const double object_share = cv::sum(object_)[0] / cv::sum(moving_)[0];
  normalise(object_);
  distance_ = bhattacharyya(object_, background_);
  double background_share = 0.0;
  for (int i = 0; i < region_.rows * region_.cols; ++i)
    if (region_.ptr<uchar>(0)[i]) background_share += background_.ptr<float>(0)[i];
  const bool contrasted = object_share >= options_.min_contrast * background_share;
  if (still_frames_ >= options_.min_still_frames && moving_seen_ >= options_.min_moving_pixels &&
      distance_ >= options_.start_distance && contrasted) {
    state_ = tracking;
    missed_ = 0;
  }
}

int ColourTracker::segment() {
  segmented_.create(working_.size(), CV_8U);
  segmented_.setTo(0);
  double peak = 0.0;
  cv::minMaxLoc(object_, nullptr, &peak);
  if (peak <= 0.0) return 0;
  const float* model = object_.ptr<float>(0);
  const uchar* inside = region_.ptr<uchar>(0);
  uchar* mask = segmented_.ptr<uchar>(0);
  const double threshold = options_.backproject_threshold * peak;
  int count = 0;
  for (size_t i = 0; i < bins_.size(); ++i) {
    const int b = bins_[i];
    if (b < 0 || !inside[b] || model[b] <= threshold) continue;
    mask[i] = 255;
    ++count;
  }
  return count;
}

Target ColourTracker::track(const Frame& frame) {
  prepare(frame.image);
  bin_pixels();
  if (uninteresting_left_ > 0) --uninteresting_left_;
  if (state_ == bootstrapping && head_still_) bootstrap();
  Target target;
  pixels_ = 0;
  if (state_ == tracking) {
    pixels_ = segment();
    double area = 0.0, value = 0.0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double peak = 0.0;
    cv::minMaxLoc(object_, nullptr, &peak);
    const uchar* mask = segmented_.ptr<uchar>(0);
    const float* model = object_.ptr<float>(0);
    for (size_t i = 0; i < bins_.size(); ++i) {
      if (!mask[i]) continue;
      // eq. 5 in Cartesian coordinates: each working pixel stands for its cell's pixels.
      sum += weight_[i] * position_[i];
      area += weight_[i];
      value += weight_[i] * model[bins_[i]] / peak;
    }
    if (pixels_ >= options_.min_pixels && area > 0.0) {
      target.valid = true;
      target.pixel = sum / area;
      target.confidence = value / area;
      missed_ = 0;
    } else if (options_.lost_frames > 0 && ++missed_ >= options_.lost_frames) {
      // The guess failed: its colours are uninteresting for a while.
      region_.copyTo(uninteresting_);
      uninteresting_left_ = options_.uninteresting_frames;
      reset_object();
    }
  } else {
    segmented_ = cv::Mat::zeros(working_.size(), CV_8U);
  }
  if (head_still_) {
    grey_.copyTo(previous_grey_);
    previous_bins_ = bins_;
  } else {
    previous_grey_.release();
  }
  return target;
}

void ColourTracker::share_model_from(const ColourTracker& lead) {
  if (lead.state_ != tracking || &lead == this) return;
  lead.object_.copyTo(object_);
  lead.region_.copyTo(region_);
  lead.background_.copyTo(background_);
  distance_ = lead.distance_;
  state_ = tracking;
}

void ColourTracker::reset_object() {
  state_ = bootstrapping;
  moving_.setTo(0);
  object_.setTo(0);
  region_.setTo(0);
  moving_seen_ = 0;
  still_frames_ = 0;
  missed_ = 0;
  distance_ = 0.0;
}

void ColourTracker::follow_lead(const Tracker& lead) {
  if (const auto* same = dynamic_cast<const ColourTracker*>(&lead)) share_model_from(*same);
}

void ColourTracker::write_report_pictures(const Frame& frame, const std::filesystem::path& run_folder) const {
  const auto folder = run_folder / "colour";
  std::filesystem::create_directories(folder);
  write_png(folder, "frame", frame.image);
  cv::Mat mask;
  segmented().convertTo(mask, CV_8U, 255.0);
  if (const LogPolarSampler* lp = sampler()) {
    const cv::Mat cortical = last_cortical();
    write_png(folder, "cortical", cortical);
    write_png(folder, "retina", lp->to_cartesian(cortical));
    write_png(folder, "segmented", lp->to_cartesian(mask));
  } else {
    write_png(folder, "segmented", mask);
  }
  auto rows = [](const cv::Mat& h) {
    nlohmann::json out = nlohmann::json::array();
    for (int r = 0; r < h.rows; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < h.cols; ++c) row.push_back(h.at<float>(r, c));
      out.push_back(row);
    }
    return out;
  };
  nlohmann::ordered_json info;
  info["t"] = frame.t;
  info["state"] = state() == tracking ? "tracking" : "bootstrapping";
  info["distance"] = distance();
  info["object"] = rows(object_histogram());
  info["background"] = rows(background_histogram());
  write_text_file(folder / "info.json", info.dump(1) + "\n");
}

}  // namespace gazelab
