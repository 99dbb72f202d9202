#include "gazelab/vision/nose_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gazelab {
namespace {

void load_cascade(cv::CascadeClassifier& c, const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw std::runtime_error("nose tracker: cascade " + file.string() +
                             " not found (Debian: apt-get install opencv-data; or set tracker.cascade_dir)");
  if (!c.load(file.string())) throw std::runtime_error("nose tracker: cascade " + file.string() + " does not load");
}

int shape_of(NoseTrackerOptions::Kernel k) {
  switch (k) {
    case NoseTrackerOptions::Kernel::rect:
      return cv::MORPH_RECT;
    case NoseTrackerOptions::Kernel::cross:
      return cv::MORPH_CROSS;
    case NoseTrackerOptions::Kernel::ellipse:
      break;
  }
  return cv::MORPH_ELLIPSE;
}

// A box's centre in pixel-centre coordinates: [x, x + w) spans pixel centres x .. x + w - 1.
Eigen::Vector2d centre_of(const cv::Rect& r) { return {r.x + 0.5 * (r.width - 1), r.y + 0.5 * (r.height - 1)}; }

}  // namespace

NoseTrackerOptions NoseTrackerOptions::preset(const std::string& name) {
  NoseTrackerOptions o;
  if (name == "paper") return o;
  if (name != "best") throw std::invalid_argument("nose tracker: unknown preset '" + name + "' (paper, best)");
  o.feature = Feature::chroma;
  o.nose_region = 0.55;
  o.scale_factor = 1.05;
  o.min_neighbors = 2;
  o.profile = Profile::frontal_miss;
  o.scale_band = 1.3;
  o.reacquire_frames = 2;
  o.kmeans_attempts = 3;
  o.detector = Detector::blazeface;
  o.blazeface_crop = 3.0;
  o.blazeface_score = 0.3;
  return o;
}

NoseTracker::NoseTracker(NoseTrackerOptions options, std::uint64_t seed)
    : options_(std::move(options)), rng_(seed ? seed : 1) {
  if (options_.scale_factor <= 1.0) throw std::invalid_argument("nose tracker: scale_factor must be > 1");
  if (options_.clusters < 2) throw std::invalid_argument("nose tracker: clusters must be >= 2");
  if (options_.reacquire_frames < 0) throw std::invalid_argument("nose tracker: reacquire_frames must be >= 0");
  if (options_.gradient_kernel < 1 || options_.gradient_kernel % 2 == 0)
    throw std::invalid_argument("nose tracker: gradient_kernel must be odd");
  const std::filesystem::path dir = options_.cascade_dir;
  load_cascade(frontal_, dir / "haarcascade_frontalface_default.xml");
  if (options_.profile != NoseTrackerOptions::Profile::off) load_cascade(profile_, dir / "haarcascade_profileface.xml");
  if (options_.detector == NoseTrackerOptions::Detector::blazeface) {
    if (options_.blazeface_crop < 1.0) throw std::invalid_argument("nose tracker: blazeface_crop must be >= 1");
    blazeface_ = std::make_unique<BlazeFace>(options_.blazeface_model);
  }
  structuring_ = cv::getStructuringElement(shape_of(options_.gradient_shape),
                                           cv::Size(options_.gradient_kernel, options_.gradient_kernel));
}

std::vector<std::string> NoseTracker::diagnostic_names() const {
  return {"face_found", "face_cascade", "face_x", "face_y", "face_w", "face_h", "window_share", "nose_found"};
}

std::vector<double> NoseTracker::diagnostics() const {
  const double nan = std::nan("");
  const double share = frame_.empty() ? 0.0 : double(window_.area()) / (double(frame_.cols) * frame_.rows);
  if (!face_found_) return {0.0, 0.0, nan, nan, nan, nan, share, 0.0};
  return {1.0,   double(cascade_),       double(face_.x), double(face_.y), double(face_.width), double(face_.height),
          share, nose_found_ ? 1.0 : 0.0};
}

bool NoseTracker::reacquiring() const { return misses_ > 0 && misses_ % (options_.reacquire_frames + 1) == 0; }

cv::Rect NoseTracker::choose_window(const cv::Size& size) const {
  const cv::Rect image(0, 0, size.width, size.height);
  if (!options_.search_window || previous_.empty()) return image;
  // In a run of misses, the whole image on every (reacquire_frames + 1)-th frame (the paper: on every one).
  if (reacquiring()) return image;
  const cv::Rect& p = previous_;
  const cv::Rect w(p.x - p.width, p.y - p.height, 3 * p.width, 3 * p.height);
  if (w.area() > options_.close_share * image.area()) return image;  // close: the window would be most of the image
  // In a corner (or at an edge) the window is clipped: "the regions inside the image that could contain the head".
  return w & image;
}

void NoseTracker::detect_with(cv::CascadeClassifier& cascade, const cv::Mat& grey, bool mirrored, int id,
                              const cv::Point& origin, const cv::Size& min_size, const cv::Size& max_size,
                              Detection& best) {
  std::vector<cv::Rect> boxes;
  std::vector<int> levels;
  std::vector<double> weights;
  // outputRejectLevels: each grouped head comes with its last stage's sum, the detector's confidence in it.
  cascade.detectMultiScale(grey, boxes, levels, weights, options_.scale_factor, options_.min_neighbors, 0, min_size,
                           max_size, true);
  for (size_t i = 0; i < boxes.size(); ++i) {
    if (i >= weights.size() || weights[i] <= best.weight) continue;
    cv::Rect b = boxes[i];
    if (mirrored) b.x = grey.cols - b.x - b.width;
    best = {b + origin, weights[i], id};
  }
}

bool NoseTracker::detect(const cv::Mat& image, const cv::Rect& window, Detection& best) {
  cv::Size min_size(options_.min_size, options_.min_size), max_size;
  const bool windowed = window.size() != image.size();
  if (windowed && options_.scale_band > 0.0) {
    const int least = std::max(options_.min_size, cvFloor(previous_.height / options_.scale_band));
    const int most = cvCeil(previous_.height * options_.scale_band);
    min_size = cv::Size(least, least);
    max_size = cv::Size(most, most);
  }
  if (window.width < min_size.width || window.height < min_size.height) return false;
  cv::Mat grey;
  cv::cvtColor(image(window), grey, cv::COLOR_BGR2GRAY);
  best = {cv::Rect(), -std::numeric_limits<double>::infinity(), 0};
  detect_with(frontal_, grey, false, 1, window.tl(), min_size, max_size, best);
  using P = NoseTrackerOptions::Profile;
  if (options_.profile == P::always || (options_.profile == P::frontal_miss && best.cascade == 0)) {
    detect_with(profile_, grey, false, 2, window.tl(), min_size, max_size, best);
    cv::Mat mirror;
    cv::flip(grey, mirror, 1);
    detect_with(profile_, mirror, true, 2, window.tl(), min_size, max_size, best);
  }
  return best.cascade != 0;
}

bool NoseTracker::detect_blazeface(const cv::Mat& image, Detection& best) {
  const cv::Rect& p = previous_;
  const int side = cvRound(options_.blazeface_crop * std::max(p.width, p.height));
  const Eigen::Vector2d c = centre_of(p);
  const cv::Rect crop(cvRound(c.x() - 0.5 * side), cvRound(c.y() - 0.5 * side), side, side);
  BlazeFaceDetection d;
  if (!blazeface_->detect(image, crop, options_.blazeface_score, d)) return false;
  const cv::Rect box = cv::Rect(cvRound(d.box.x), cvRound(d.box.y), cvRound(d.box.width), cvRound(d.box.height)) &
                       cv::Rect(0, 0, image.cols, image.rows);
  if (box.area() <= 0) return false;
  const cv::Point2d nose = d.keypoints[BlazeFaceDetection::nose_tip];
  best = {box, d.score, 3, true, {nose.x, nose.y}};
  return true;
}

bool NoseTracker::find_nose(const cv::Mat& image, const Eigen::Vector2d& centre, Eigen::Vector2d& tip) {
  const double s = options_.nose_region;
  const cv::Rect central(cvRound(centre.x() + 0.5 - 0.5 * s * face_.width),
                         cvRound(centre.y() + 0.5 - 0.5 * s * face_.height), std::max(1, cvRound(s * face_.width)),
                         std::max(1, cvRound(s * face_.height)));
  region_ = central & cv::Rect(0, 0, image.cols, image.rows);
  if (region_.area() < options_.clusters) return false;
  const cv::Mat roi = image(region_);
  cv::Mat lab;
  cv::cvtColor(roi, lab, cv::COLOR_BGR2Lab);
  cv::Mat channels[3];
  cv::split(lab, channels);
  // Fig. 2: the a channel equalised, ANDed with the image; the gradient (dilate - erode, eq. 2) on b.
  cv::equalizeHist(channels[1], a_eq_);
  cv::Mat a3;
  cv::merge(std::vector<cv::Mat>{a_eq_, a_eq_, a_eq_}, a3);
  cv::bitwise_and(roi, a3, and_image_);
  cv::morphologyEx(channels[2], gradient_, cv::MORPH_GRADIENT, structuring_);

  const int n = region_.area();
  const bool chroma = options_.feature == NoseTrackerOptions::Feature::chroma;
  const bool lightness = chroma && options_.lightness_weight > 0.0;
  cv::Mat samples(n, chroma ? (lightness ? 3 : 2) : 4, CV_32F);
  for (int y = 0, i = 0; y < region_.height; ++y)
    for (int x = 0; x < region_.width; ++x, ++i) {
      float* f = samples.ptr<float>(i);
      if (chroma) {
        f[0] = lab.at<cv::Vec3b>(y, x)[1];
        f[1] = lab.at<cv::Vec3b>(y, x)[2];
        if (lightness) f[2] = static_cast<float>(lab.at<cv::Vec3b>(y, x)[0] * options_.lightness_weight);
      } else {
        const cv::Vec3b& c = and_image_.at<cv::Vec3b>(y, x);
        f[0] = c[0];
        f[1] = c[1];
        f[2] = c[2];
        f[3] = gradient_.at<uchar>(y, x);
      }
    }
  // cv::kmeans draws its random centres from cv::theRNG(): ours stands in for it, so runs repeat for a seed and
  // leave the thread's generator as they found it.
  cv::Mat labels, centres;
  {
    cv::RNG& global = cv::theRNG();
    const cv::RNG saved = global;
    global = rng_;
    cv::kmeans(samples, options_.clusters, labels,
               cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, options_.kmeans_max_iterations,
                                options_.kmeans_epsilon),
               options_.kmeans_attempts, cv::KMEANS_RANDOM_CENTERS, centres);
    rng_ = global;
    global = saved;
  }
  labels_ = labels.reshape(1, region_.height);
  labels_.convertTo(labels_, CV_8U);
  // The nose cluster: the one whose pixels are reddest on average (highest mean a*), the nose's colour against
  // the skin (the paper does not say which cluster it takes).
  std::vector<double> sum(options_.clusters, 0.0);
  std::vector<int> count(options_.clusters, 0);
  for (int y = 0; y < region_.height; ++y)
    for (int x = 0; x < region_.width; ++x) {
      const int k = labels_.at<uchar>(y, x);
      sum[k] += channels[1].at<uchar>(y, x);
      ++count[k];
    }
  int nose = -1;
  for (int k = 0; k < options_.clusters; ++k)
    if (count[k] > 0 && (nose < 0 || sum[k] / count[k] > sum[nose] / count[nose])) nose = k;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(labels_ == nose, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  double largest = 0.0;
  for (auto& c : contours)
    if (const double area = cv::contourArea(c); area > largest) {
      largest = area;
      contour_ = c;
    }
  if (contour_.empty()) return false;
  // Fig. 3c: the centroid of the contour from its moments (Green's theorem over the polygon through the boundary
  // pixels' centres: pixel-centre coordinates, sub-pixel).
  const cv::Moments m = cv::moments(contour_);
  if (m.m00 <= 0.0) return false;  // a line of pixels encloses nothing
  tip = {region_.x + m.m10 / m.m00, region_.y + m.m01 / m.m00};
  return true;
}

Target NoseTracker::track(const Frame& frame) {
  if (frame.image.type() != CV_8UC3) throw std::invalid_argument("nose tracker: expected a BGR 8-bit image");
  frame_ = frame.image;
  last_previous_ = previous_;
  window_ = choose_window(frame.image.size());
  Detection head;
  // BlazeFace on its crop around the last head (a close head or one in a corner too: the crop is its own, black
  // where it leaves the image); the cascades at start-up, on the whole image's frames of a run of misses, and where
  // BlazeFace finds none.
  const bool blaze = blazeface_ && options_.search_window && !previous_.empty() && !reacquiring();
  face_found_ = (blaze && detect_blazeface(frame.image, head)) || detect(frame.image, window_, head);
  nose_found_ = false;
  region_ = cv::Rect();
  a_eq_.release();
  and_image_.release();
  gradient_.release();
  labels_.release();
  contour_.clear();
  Target target;
  if (!face_found_) {
    face_ = cv::Rect();
    cascade_ = 0;
    ++misses_;  // the next frame searches the whole image, or (reacquire_frames) the last head's window
    return target;
  }
  face_ = head.box;
  cascade_ = head.cascade;
  previous_ = face_;
  misses_ = 0;
  target.valid = true;
  target.size_px = face_.height;
  Eigen::Vector2d tip;
  const Eigen::Vector2d centre = head.keypoint && options_.region_on_keypoint ? head.nose : centre_of(face_);
  nose_found_ = options_.nose_stage && find_nose(frame.image, centre, tip);
  tip_ = nose_found_ ? tip : centre;
  target.pixel = tip_;
  target.confidence = nose_found_ ? 1.0 : 0.5;
  return target;
}

std::vector<std::pair<std::string, cv::Mat>> NoseTracker::maps() const {
  auto out = stages();
  std::erase_if(out, [](const auto& stage) { return stage.second.empty(); });
  return out;
}

std::vector<std::pair<std::string, cv::Mat>> NoseTracker::stages() const {
  std::vector<std::pair<std::string, cv::Mat>> out;
  cv::Mat window;
  if (!frame_.empty()) {
    // Fig. 1: the last head box (yellow) and the eight blocks around it (grey), the window searched (blue), the head
    // found (green).
    window = frame_.clone();
    const cv::Rect& p = last_previous_;
    if (!p.empty())
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          cv::rectangle(window, cv::Rect(p.x + i * p.width, p.y + j * p.height, p.width, p.height),
                        i == 0 && j == 0 ? cv::Scalar(0, 220, 255) : cv::Scalar(160, 160, 160), 1);
    cv::rectangle(window, window_, cv::Scalar(255, 80, 0), 2);
    if (face_found_) cv::rectangle(window, face_, cv::Scalar(0, 200, 0), 1);
  }
  out.emplace_back("search_window", window);
  const bool face = face_found_ && !frame_.empty();
  out.emplace_back("head", face ? frame_(face_).clone() : cv::Mat());
  const bool region = face && !region_.empty();
  out.emplace_back("nose_region", region ? frame_(region_).clone() : cv::Mat());
  out.emplace_back("lab_a_equalised", a_eq_.clone());
  out.emplace_back("and_image", and_image_.clone());
  out.emplace_back("gradient_b", gradient_.clone());
  cv::Mat clusters, contour, tip;
  if (region && !labels_.empty()) {
    // Fig. 3a: each cluster in its own colour.
    static const cv::Vec3b palette[] = {{200, 60, 40}, {40, 180, 60}, {40, 60, 220},   {0, 200, 230},
                                        {200, 0, 200}, {230, 200, 0}, {120, 120, 120}, {255, 255, 255}};
    clusters.create(labels_.size(), CV_8UC3);
    for (int y = 0; y < labels_.rows; ++y)
      for (int x = 0; x < labels_.cols; ++x) clusters.at<cv::Vec3b>(y, x) = palette[labels_.at<uchar>(y, x) % 8];
    contour = frame_(region_).clone();
    if (!contour_.empty())
      cv::drawContours(contour, std::vector<std::vector<cv::Point>>{contour_}, 0, cv::Scalar(0, 255, 0), 1);
  }
  if (face) {
    // Fig. 3c: the tip on the head.
    tip = frame_(face_).clone();
    const cv::Point p(cvRound(tip_.x() - face_.x), cvRound(tip_.y() - face_.y));
    cv::drawMarker(tip, p, nose_found_ ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 0, 255), cv::MARKER_CROSS, 7, 1);
  }
  out.emplace_back("kmeans", clusters);
  out.emplace_back("nose_contour", contour);
  out.emplace_back("nose_tip", tip);
  return out;
}

void NoseTracker::write_report_pictures(const Frame& frame, const std::filesystem::path& run_folder) const {
  const auto folder = run_folder / "nose";
  std::filesystem::create_directories(folder);
  nlohmann::ordered_json info;
  info["t"] = frame.t;
  info["stages"] = nlohmann::json::array();
  for (const auto& [name, image] : maps()) {
    write_png(folder, name, image);
    info["stages"].push_back(name);
  }
  write_text_file(folder / "info.json", info.dump(1) + "\n");
}

}  // namespace gazelab
