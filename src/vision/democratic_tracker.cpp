#include "gazelab/vision/democratic_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gazelab {
namespace {

constexpr double kPi = std::numbers::pi;

// UV of an RGB colour, as OpenCV's BGR2YUV computes it (U, V centred on 128).
cv::Vec3d yuv_of(const cv::Vec3d& rgb) {
  const cv::Mat bgr(1, 1, CV_8UC3, cv::Scalar(rgb[2], rgb[1], rgb[0]));
  cv::Mat yuv;
  cv::cvtColor(bgr, yuv, cv::COLOR_BGR2YUV);
  const cv::Vec3b p = yuv.at<cv::Vec3b>(0, 0);
  return {double(p[0]), double(p[1]), double(p[2])};
}

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// The colour model's similarity of one YUV pixel (table over V, U), 0 outside the accepted brightness.
float membership(const cv::Mat& table, const cv::Vec3b& p, float y_lo, float y_hi) {
  return (p[0] < y_lo || p[0] > y_hi) ? 0.0f : table.at<float>(p[2], p[1]);
}

}  // namespace

DemocraticTracker::DemocraticTracker(DemocraticOptions options) : options_(options) {
  if (options_.template_size % 2 == 0 || options_.motion_blur % 2 == 0 || options_.color_blur % 2 == 0)
    throw std::invalid_argument("template and blur sizes must be odd");
  if (options_.motion_interval < 1) throw std::invalid_argument("the motion interval must be at least one frame");
  if (options_.occlusion_hold && !(options_.subpixel && options_.world_prediction))
    throw std::invalid_argument(
        "occlusion_hold needs subpixel (which finds the merge) and world_prediction (whose directions it coasts on)");
  if (options_.hold_velocity_frames < 1) throw std::invalid_argument("hold_velocity_frames must be at least 1");
  for (int i = 0; i < 4; ++i)
    if (options_.disabled[i]) options_.initial_reliability[i] = 0.0;
  reliability_ = options_.initial_reliability;
  const cv::Vec3d yuv = yuv_of(options_.color.rgb);
  const double u = yuv[1] - 128.0, v = yuv[2] - 128.0;
  table0_ = slice_table(std::atan2(v, u), std::hypot(u, v));
  table_ = table0_.clone();
  y_mean0_ = y_mean_ = yuv[0];
  for (auto& s : saliency_) s = cv::Mat::zeros(options_.height, options_.width, CV_32F);
  result_ = cv::Mat::zeros(options_.height, options_.width, CV_32F);
}

cv::Mat DemocraticTracker::slice_table(double hue, double saturation) const {
  // The rectangle |h - hue| < sigma_h, |s - saturation| < sigma_s in polar UV, drawn as a pie-slice polygon.
  cv::Mat table = cv::Mat::zeros(256, 256, CV_32F);
  const double s0 = std::max(0.0, saturation - options_.color.saturation_width);
  const double s1 = saturation + options_.color.saturation_width;
  std::vector<cv::Point> poly;
  const int n = 12;
  for (int i = 0; i <= n; ++i) {
    const double a = hue - options_.color.hue_width + 2.0 * options_.color.hue_width * i / n;
    poly.emplace_back(cvRound(128 + s1 * std::cos(a)), cvRound(128 + s1 * std::sin(a)));
  }
  for (int i = n; i >= 0; --i) {
    const double a = hue - options_.color.hue_width + 2.0 * options_.color.hue_width * i / n;
    poly.emplace_back(cvRound(128 + s0 * std::cos(a)), cvRound(128 + s0 * std::sin(a)));
  }
  cv::fillPoly(table, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(1.0));  // x = U, y = V
  return table;
}

void DemocraticTracker::motion_cue(const cv::Mat& gray) {
  cv::Mat& a = saliency_[motion];
  if (previous_grays_.size() < static_cast<size_t>(options_.motion_interval)) {
    a.setTo(0);
    return;
  }
  cv::Mat diff;
  cv::absdiff(gray, previous_grays_.front(), diff);
  cv::threshold(diff, diff, options_.motion_threshold, 1.0, cv::THRESH_BINARY);
  diff.convertTo(a, CV_32F);
  cv::GaussianBlur(a, a, cv::Size(options_.motion_blur, options_.motion_blur), 0);
}

void DemocraticTracker::color_cue(const cv::Mat& yuv) {
  cv::Mat& a = saliency_[color];
  const float y_lo = static_cast<float>(y_mean_ - options_.color.brightness_width);
  const float y_hi = static_cast<float>(y_mean_ + options_.color.brightness_width);
  for (int r = 0; r < yuv.rows; ++r) {
    const cv::Vec3b* p = yuv.ptr<cv::Vec3b>(r);
    float* out = a.ptr<float>(r);
    for (int c = 0; c < yuv.cols; ++c) out[c] = membership(table_, p[c], y_lo, y_hi);
  }
  cv::GaussianBlur(a, a, cv::Size(options_.color_blur, options_.color_blur), 0);
}

void DemocraticTracker::shape_cue(const cv::Mat& gray) {
  cv::Mat& a = saliency_[shape];
  if (template_.empty()) {
    // No prior shape: an arbitrary model (the image centre), with zero reliability until the others agree.
    const int t = options_.template_size;
    gray(cv::Rect((gray.cols - t) / 2, (gray.rows - t) / 2, t, t)).convertTo(template0_, CV_32F);
    template_ = template0_.clone();
  }
  // eq. 16, lowest is most similar: cv::matchTemplate's TM_SQDIFF_NORMED, sum (T - I)^2 / sqrt(sum T^2 sum I^2)
  // over each window, computed directly: filter2D correlates the (default 7x7) kernel in place, where matchTemplate
  // goes through DFTs, which took 0.35 of DI's 0.83 ms a frame at 160x120 (BM_DemocraticTracker).
  const int t = options_.template_size, h = t / 2;
  cv::Mat gray_f, cross, energy;
  gray.convertTo(gray_f, CV_32F);
  cv::filter2D(gray_f, cross, CV_32F, template_, cv::Point(-1, -1), 0, cv::BORDER_CONSTANT);
  cv::boxFilter(gray_f.mul(gray_f), energy, CV_32F, cv::Size(t, t), cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
  const double tt = cv::sum(template_.mul(template_))[0];
  const cv::Rect valid(h, h, gray.cols - t + 1, gray.rows - t + 1);
  cv::Mat match(valid.size(), CV_32F);
  for (int r = 0; r < valid.height; ++r) {
    const float* c = cross.ptr<float>(r + h) + h;
    const float* e = energy.ptr<float>(r + h) + h;
    float* out = match.ptr<float>(r);
    for (int x = 0; x < valid.width; ++x) {
      // As matchTemplate has it: within [0, 1], and 1 where either window is black.
      const double denom = std::sqrt(tt * e[x]), num = tt - 2.0 * c[x] + e[x];
      out[x] = num < denom ? static_cast<float>(std::max(0.0, num / denom)) : 1.0f;
    }
  }
  double lo, hi;
  cv::minMaxLoc(match, &lo, &hi);
  a.setTo(0);
  cv::Mat inner = a(valid);
  if (hi > lo) {
    // eq. 17: A = max(0, 1 - (A~ - min) / (K (max - min)))
    match.convertTo(inner, CV_32F, -1.0 / (options_.shape_k * (hi - lo)), 1.0 + lo / (options_.shape_k * (hi - lo)));
    cv::max(inner, 0.0, inner);
  }
}

cv::Point2d DemocraticTracker::frame_pixel(const Frame& frame, cv::Point2d tracking) const {
  const double sx = static_cast<double>(frame.image.cols) / options_.width;
  const double sy = static_cast<double>(frame.image.rows) / options_.height;
  return {(tracking.x + 0.5) * sx - 0.5, (tracking.y + 0.5) * sy - 0.5};
}

cv::Point2d DemocraticTracker::tracking_pixel(const Frame& frame, cv::Point2d pixel) const {
  const double sx = static_cast<double>(frame.image.cols) / options_.width;
  const double sy = static_cast<double>(frame.image.rows) / options_.height;
  return {(pixel.x + 0.5) / sx - 0.5, (pixel.y + 0.5) / sy - 0.5};
}

std::optional<Eigen::Vector3d> DemocraticTracker::direction_of(const Frame& frame, cv::Point2d tracking) const {
  if (!frame.pose) return std::nullopt;
  const cv::Point2d pixel = frame_pixel(frame, tracking);
  return (frame.pose->rotation * frame.K.ray({pixel.x, pixel.y})).normalized();
}

std::optional<cv::Point2d> DemocraticTracker::tracking_pixel_of(const Frame& frame,
                                                                const Eigen::Vector3d& direction) const {
  if (!frame.pose) return std::nullopt;
  const Eigen::Vector3d c = frame.pose->rotation.transpose() * direction;
  if (c.z() <= 0.0) return std::nullopt;
  const Eigen::Vector2d pixel = frame.K.project(c);
  return tracking_pixel(frame, {pixel.x(), pixel.y()});
}

void DemocraticTracker::prediction_cue(const Frame& frame) {
  cv::Mat& a = saliency_[prediction];
  std::optional<cv::Point2d> predicted;
  if (options_.world_prediction && frame.pose) {
    // eq. 14 on the directions (constant rate), seen through this frame's pose.
    if (last_direction_ && before_last_direction_)
      predicted = tracking_pixel_of(frame, (2.0 * *last_direction_ - *before_last_direction_).normalized());
  } else if (last_ && before_last_) {
    predicted = *last_ + (*last_ - *before_last_);  // eq. 14
  }
  const cv::Point2d p = predicted.value_or(cv::Point2d());
  if (!predicted || p.x < 0 || p.y < 0 || p.x > a.cols - 1 || p.y > a.rows - 1) {
    a.setTo(0.1);
    return;
  }
  // The Gaussian blob is separable: exp(-dx^2/2s^2) * exp(-dy^2/2s^2).
  const double k = -1.0 / (2.0 * options_.prediction_sigma * options_.prediction_sigma);
  std::vector<float> gx(a.cols);
  for (int c = 0; c < a.cols; ++c) gx[c] = static_cast<float>(std::exp(k * (c - p.x) * (c - p.x)));
  for (int r = 0; r < a.rows; ++r) {
    const float gy = static_cast<float>(std::exp(k * (r - p.y) * (r - p.y)));
    float* out = a.ptr<float>(r);
    for (int c = 0; c < a.cols; ++c) out[c] = gy * gx[c];
  }
}

void DemocraticTracker::adapt_color(const cv::Mat& yuv, cv::Point at, bool detected) {
  const double alpha = options_.alpha_cue;
  if (!detected) {
    cv::addWeighted(table0_, alpha, table_, 1.0 - alpha, 0.0, table_);
    y_mean_ = alpha * y_mean0_ + (1.0 - alpha) * y_mean_;
    return;
  }
  // Average colour of the 3x3 patch at the estimate, in polar UV; adapt only where the patch's hue is uniform.
  const cv::Rect patch = cv::Rect(at.x - 1, at.y - 1, 3, 3) & cv::Rect(0, 0, yuv.cols, yuv.rows);
  double sy = 0, su = 0, sv = 0;
  std::vector<double> hues;
  for (int r = patch.y; r < patch.y + patch.height; ++r)
    for (int c = patch.x; c < patch.x + patch.width; ++c) {
      const cv::Vec3b p = yuv.at<cv::Vec3b>(r, c);
      sy += p[0];
      su += p[1] - 128.0;
      sv += p[2] - 128.0;
      hues.push_back(std::atan2(p[2] - 128.0, p[1] - 128.0));
    }
  const double n = static_cast<double>(hues.size());
  const double hue = std::atan2(sv / n, su / n), sat = std::hypot(su / n, sv / n);
  double var = 0;
  for (double h : hues) var += wrap(h - hue) * wrap(h - hue);
  if (std::sqrt(var / n) >= options_.color.hue_width) return;
  cv::addWeighted(slice_table(hue, sat), alpha, table_, 1.0 - alpha, 0.0, table_);
  y_mean_ = alpha * (sy / n) + (1.0 - alpha) * y_mean_;
}

void DemocraticTracker::adapt_shape(const cv::Mat& gray, cv::Point at, bool detected) {
  const double alpha = options_.alpha_cue;
  if (!detected) {
    cv::addWeighted(template0_, alpha, template_, 1.0 - alpha, 0.0, template_);
    return;
  }
  const int h = options_.template_size / 2;
  const cv::Rect patch(at.x - h, at.y - h, options_.template_size, options_.template_size);
  if ((patch & cv::Rect(0, 0, gray.cols, gray.rows)) != patch) return;  // too near the border for a whole patch
  cv::Mat f;
  gray(patch).convertTo(f, CV_32F);
  if (options_.shape_start == DemocraticOptions::ShapeStart::whole && !shape_bootstrapped_) {
    // Changed from the paper: the arbitrary first template is replaced whole by an agreed-on patch (and that
    // becomes the model it relaxes to). Blending in at alpha_cue = 0.05 from an arbitrary patch takes so many
    // frames that a target which stops moving is lost before the shape cue can take over from motion. The patch
    // is taken once the target has been held for a few frames and is nearly still, because while it moves the
    // estimate trails it by a few pixels (the difference image is strongest at the trailing edge) and a 7x7
    // template taken there would hold that offset for good.
    if (held_frames_ < 5 || !last_ || !before_last_ || cv::norm(*last_ - *before_last_) > 0.5) return;
    template_ = f.clone();
    template0_ = f.clone();
    shape_bootstrapped_ = true;
    return;
  }
  cv::addWeighted(f, alpha, template_, 1.0 - alpha, 0.0, template_);
}

std::optional<DemocraticTracker::Region> DemocraticTracker::colour_centroid(const cv::Mat& frame_yuv,
                                                                            cv::Point2d at) const {
  const double scale = static_cast<double>(frame_yuv.cols) / options_.width;
  const int r = std::max(1, static_cast<int>(std::lround(options_.refine_radius * scale)));
  const cv::Point c(cvRound(at.x), cvRound(at.y));
  const cv::Rect window =
      cv::Rect(c.x - r, c.y - r, 2 * r + 1, 2 * r + 1) & cv::Rect(0, 0, frame_yuv.cols, frame_yuv.rows);
  if (window.empty()) return std::nullopt;
  // Membership: the colour table's similarity where the brightness is accepted, as the colour cue has it unblurred.
  const float y_lo = static_cast<float>(y_mean_ - options_.color.brightness_width);
  const float y_hi = static_cast<float>(y_mean_ + options_.color.brightness_width);
  cv::Mat m(window.size(), CV_32F);
  for (int y = 0; y < window.height; ++y) {
    const cv::Vec3b* p = frame_yuv.ptr<cv::Vec3b>(window.y + y) + window.x;
    float* out = m.ptr<float>(y);
    for (int x = 0; x < window.width; ++x) out[x] = membership(table_, p[x], y_lo, y_hi);
  }
  // The region connected to the estimate: the component under it, else the one nearest to it.
  cv::Mat labels;
  const cv::Mat inside = m >= 0.5f;
  if (cv::connectedComponents(inside, labels, 8, CV_32S) < 2) return std::nullopt;
  int label = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (int y = 0; y < window.height && nearest > 0; ++y)
    for (int x = 0; x < window.width; ++x) {
      const int l = labels.at<int>(y, x);
      const double d = std::hypot(window.x + x - at.x, window.y + y - at.y);
      if (l != 0 && d < nearest) {
        nearest = d;
        label = l;
      }
    }
  double sw = 0, sx = 0, sy = 0;
  for (int y = 0; y < window.height; ++y)
    for (int x = 0; x < window.width; ++x) {
      if (labels.at<int>(y, x) != label) continue;
      const double w = m.at<float>(y, x);
      sw += w;
      sx += w * (window.x + x);
      sy += w * (window.y + y);
    }
  return Region{{sx / sw, sy / sw}, sw};
}

std::vector<std::string> DemocraticTracker::diagnostic_names() const {
  return {"rel_motion", "rel_color", "rel_shape", "rel_prediction", "result_max"};
}

std::vector<std::pair<std::string, cv::Mat>> DemocraticTracker::maps() const {
  std::vector<std::pair<std::string, cv::Mat>> out;
  auto add = [&](const char* name, const cv::Mat& m) {
    if (m.empty()) return;
    cv::Mat m8;
    m.convertTo(m8, CV_8U, 255.0);
    out.emplace_back(name, m8);
  };
  for (int c = 0; c < 4; ++c) add(kCueNames[c], saliency_[c]);
  add("result", result_);
  return out;
}

std::vector<double> DemocraticTracker::diagnostics() const {
  return {reliability_[motion], reliability_[color], reliability_[shape], reliability_[prediction], result_max_};
}

void DemocraticTracker::share_models_from(const DemocraticTracker& other) {
  other.table_.copyTo(table_);
  y_mean_ = other.y_mean_;
  if (!other.template_.empty()) other.template_.copyTo(template_);
  if (template0_.empty() && !other.template0_.empty()) other.template0_.copyTo(template0_);
}

Target DemocraticTracker::track(const Frame& frame) {
  if (frame.image.empty() || frame.image.type() != CV_8UC3) throw std::invalid_argument("need a BGR image");
  cv::Mat image = frame.image;
  const cv::Size size(options_.width, options_.height);
  if (image.size() != size) cv::resize(frame.image, image, size, 0, 0, cv::INTER_AREA);
  cv::Mat gray, yuv;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(image, yuv, cv::COLOR_BGR2YUV);

  motion_cue(gray);
  color_cue(yuv);
  shape_cue(gray);
  prediction_cue(frame);

  // eq. 1 and 2: the weighted sum, and its maximum if above T.
  result_.setTo(0);
  for (int i = 0; i < 4; ++i)
    if (reliability_[i] > 0.0) cv::scaleAdd(saliency_[i], reliability_[i], result_, result_);
  cv::Point at;
  cv::minMaxLoc(result_, nullptr, &result_max_, nullptr, &at);
  const bool detected = result_max_ > options_.detection_threshold;

  const auto reliability_before = reliability_;
  bool coasted = false;  // occlusion_hold: this frame's estimate is the coasting direction's
  if (detected) {
    // eq. 3 and 4: quality is the saliency at the estimate above the cue's mean, normalised over cues.
    std::array<double, 4> q{};
    double sum = 0;
    for (int i = 0; i < 4; ++i) {
      if (options_.disabled[i]) continue;
      q[i] = std::max(0.0, saliency_[i].at<float>(at) - cv::mean(saliency_[i])[0]);
      sum += q[i];
    }
    for (int i = 0; i < 4; ++i) {
      const double qi = sum > 0 ? q[i] / sum : 0.0;
      reliability_[i] = options_.alpha_reliability * qi + (1.0 - options_.alpha_reliability) * reliability_[i];
    }
  } else {
    for (int i = 0; i < 4; ++i)
      reliability_[i] = options_.alpha_reliability * options_.initial_reliability[i] +
                        (1.0 - options_.alpha_reliability) * reliability_[i];
  }
  Target target;
  if (detected) {
    cv::Point2d estimate(at.x, at.y);
    if (options_.estimate == DemocraticOptions::Estimate::centroid) {
      // Changed from the paper's bare argmax (options: estimate): the R-weighted centroid of the connected region
      // around the maximum where R is within 10% of it.
      cv::Mat top = result_ >= 0.9 * result_max_, labels;
      cv::connectedComponents(top, labels, 8, CV_32S);
      const int label = labels.at<int>(at);
      double sw = 0, sx = 0, sy = 0;
      const cv::Rect window = cv::Rect(at.x - 8, at.y - 8, 17, 17) & cv::Rect(0, 0, result_.cols, result_.rows);
      for (int r = window.y; r < window.y + window.height; ++r)
        for (int c = window.x; c < window.x + window.width; ++c) {
          if (labels.at<int>(r, c) != label) continue;
          const double w = result_.at<float>(r, c);
          sw += w;
          sx += w * c;
          sy += w * r;
        }
      estimate = {sx / sw, sy / sw};
    }
    // Between the tracking image's pixels and the frame's (pixel centres at integers in both).
    cv::Point2d pixel = frame_pixel(frame, estimate);
    if (options_.subpixel) {
      cv::Mat frame_yuv = yuv;
      if (frame.image.size() != size) cv::cvtColor(frame.image, frame_yuv, cv::COLOR_BGR2YUV);
      std::optional<Region> region;
      for (int i = 0; i < options_.refine_iterations; ++i)
        if (auto c = colour_centroid(frame_yuv, region ? region->centre : pixel)) region = c;
      // A region that has suddenly grown has merged with something of the target's colour (a distractor
      // crossing in front): its centroid is no longer the target's. Then the last offset from eq. 2's estimate
      // stands in, until the region is within refine_growth of the area it had then (or refine_hold_frames have
      // passed: it has truly grown).
      const bool merged = region && region_area_ > 0 && region->area > options_.refine_growth * region_area_ &&
                          ++merged_frames_ <= options_.refine_hold_frames;
      if (region && !merged) {
        region_area_ = region->area;
        refine_offset_ = region->centre - pixel;
        pixel = region->centre;
        merged_frames_ = 0;
      } else {
        if (merged && options_.occlusion_hold && !directions_.empty()) {  // (the hold comes with world_prediction)
          // The hold: the target's direction before the merge, coasting at its mean rate then.
          const Eigen::Vector3d from = coasting_ ? coast_ : directions_.back();
          const Eigen::Vector3d rate =
              coasting_ ? coast_rate_
                        : Eigen::Vector3d((directions_.back() - directions_.front()) /
                                          std::max(1.0, static_cast<double>(directions_.size() - 1)));
          const Eigen::Vector3d direction = (from + rate).normalized();
          if (const auto coasting_at = tracking_pixel_of(frame, direction)) {
            coasted = coasting_ = true;
            coast_ = direction;
            coast_rate_ = rate;
            estimate = *coasting_at;
            reliability_ = reliability_before;  // nothing learnt from a frame whose maximum may be the distractor's
            pixel = frame_pixel(frame, estimate);
          }
        }
        pixel += refine_offset_;
      }
    }
    ++held_frames_;
    before_last_ = last_;
    last_ = estimate;
    before_last_direction_ = last_direction_;
    last_direction_ = direction_of(frame, estimate);
    if (coasted) {
      before_last_direction_ = (coast_ - coast_rate_).normalized();  // eq. 14 on them coasts on at the same rate
    } else {
      coasting_ = false;
      if (last_direction_)
        directions_.push_back(*last_direction_);
      else
        directions_.clear();  // a frame without a pose: no rate to coast at
      while (directions_.size() > static_cast<size_t>(std::max(1, options_.hold_velocity_frames)))
        directions_.pop_front();
    }
    target.valid = true;
    target.pixel = {pixel.x, pixel.y};
    target.confidence = result_max_;
    at = cv::Point(cvRound(estimate.x), cvRound(estimate.y));
  } else {
    held_frames_ = 0;
    before_last_.reset();
    last_.reset();
    before_last_direction_.reset();
    last_direction_.reset();
    directions_.clear();
    coasting_ = false;
    region_area_ = 0;  // a target found again starts its sub-pixel read-out afresh
    refine_offset_ = {};
    merged_frames_ = 0;
  }
  // eq. 5: the cue models move towards the features at the estimate, or back to their initial values.
  if (!coasted) {
    adapt_color(yuv, at, detected);
    adapt_shape(gray, at, detected);
  }
  previous_grays_.push_back(gray);
  while (previous_grays_.size() > static_cast<size_t>(options_.motion_interval)) previous_grays_.pop_front();
  return target;
}

void DemocraticTracker::follow_lead(const Tracker& lead) {
  if (const auto* same = dynamic_cast<const DemocraticTracker*>(&lead)) share_models_from(*same);
}

void DemocraticTracker::write_report_pictures(const Frame& frame, const std::filesystem::path& run_folder) const {
  const auto folder = run_folder / "saliency";
  std::filesystem::create_directories(folder);
  cv::Mat small;
  cv::resize(frame.image, small, result().size(), 0, 0, cv::INTER_AREA);
  write_png(folder, "frame", small);
  nlohmann::ordered_json info;
  info["t"] = frame.t;
  for (const auto& [name, m8] : maps()) write_png(folder, name, m8);  // the four cues' and the result (1.0 = 255)
  for (int c = 0; c < 4; ++c) info["reliability"][kCueNames[c]] = reliability(static_cast<Cue>(c));
  info["result_max"] = result_max();
  write_text_file(folder / "info.json", info.dump(2) + "\n");
}

}  // namespace gazelab
