#include "gazelab/vision/blazeface.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gazelab {
namespace {

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

}  // namespace

BlazeFace::BlazeFace(const std::string& model) {
  if (!std::filesystem::is_regular_file(model))
    throw std::runtime_error("blazeface: model " + model + " not found (scripts/setup.sh fetches it)");
  try {
    net_ = cv::dnn::readNetFromONNX(model);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("blazeface: model " + model + " does not load: " + e.what());
  }
  if (net_.empty()) throw std::runtime_error("blazeface: model " + model + " does not load");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  outputs_ = net_.getUnconnectedOutLayersNames();
  if (outputs_.size() != 4) throw std::runtime_error("blazeface: model " + model + " does not have 4 outputs");
  // The 16 x 16 grid with 2 anchors a cell, then the 8 x 8 grid with 6.
  for (const auto& [grid, per_cell] : {std::pair{16, 2}, std::pair{8, 6}})
    for (int y = 0; y < grid; ++y)
      for (int x = 0; x < grid; ++x)
        for (int a = 0; a < per_cell; ++a) anchors_.emplace_back((x + 0.5f) / grid, (y + 0.5f) / grid);
}

bool BlazeFace::detect(const cv::Mat& bgr, const cv::Rect& crop, double min_score, BlazeFaceDetection& out) {
  if (crop.width <= 0 || crop.width != crop.height) throw std::invalid_argument("blazeface: the crop must be square");
  // The crop, black where it leaves the image.
  square_.create(crop.size(), CV_8UC3);
  square_.setTo(cv::Scalar::all(0));
  const cv::Rect inside = crop & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (inside.empty()) return false;
  bgr(inside).copyTo(square_(inside - crop.tl()));
  cv::resize(square_, resized_, cv::Size(input_size, input_size), 0, 0, cv::INTER_AREA);
  cv::cvtColor(resized_, resized_, cv::COLOR_BGR2RGB);
  resized_.convertTo(input_, CV_32FC3, 1.0 / 127.5, -1.0);
  // NHWC: the image's own layout, one batch.
  const int shape[] = {1, input_size, input_size, 3};
  net_.setInput(cv::Mat(4, shape, CV_32F, input_.ptr<float>(0)));
  std::vector<cv::Mat> results;
  net_.forward(results, outputs_);
  // Scores (1, n, 1) and regressions (1, n, 16) of the 512 anchors and of the 384, whatever order they come in.
  const cv::Mat *scores[2] = {nullptr, nullptr}, *boxes[2] = {nullptr, nullptr};
  for (const cv::Mat& r : results) {
    if (r.dims != 3) throw std::runtime_error("blazeface: unexpected output shape");
    const int which = r.size[1] == 512 ? 0 : r.size[1] == 384 ? 1 : -1;
    if (which < 0) throw std::runtime_error("blazeface: unexpected output shape");
    (r.size[2] == 1 ? scores : boxes)[which] = &r;
  }
  if (!scores[0] || !scores[1] || !boxes[0] || !boxes[1]) throw std::runtime_error("blazeface: unexpected outputs");
  const auto score_of = [&](int i) {
    const float logit = i < 512 ? scores[0]->ptr<float>(0)[i] : scores[1]->ptr<float>(0)[i - 512];
    return 1.0 / (1.0 + std::exp(-std::clamp(static_cast<double>(logit), -80.0, 80.0)));
  };
  const auto regression = [&](int i) {
    return i < 512 ? boxes[0]->ptr<float>(0) + 16 * i : boxes[1]->ptr<float>(0) + 16 * (i - 512);
  };
  const double side = crop.width;
  const auto decode = [&](int i, BlazeFaceDetection& d) {
    const float* r = regression(i);
    const cv::Point2f a = anchors_[i];
    const double cx = (a.x + r[0] / input_size) * side + crop.x, cy = (a.y + r[1] / input_size) * side + crop.y;
    const double w = r[2] / input_size * side, h = r[3] / input_size * side;
    d.box = cv::Rect2d(cx - 0.5 * w, cy - 0.5 * h, w, h);
    for (int k = 0; k < 6; ++k)
      d.keypoints[k] = {(a.x + r[4 + 2 * k] / input_size) * side + crop.x,
                        (a.y + r[5 + 2 * k] / input_size) * side + crop.y};
  };
  int best = -1;
  double best_score = min_score;
  const int n = static_cast<int>(anchors_.size());
  std::vector<double> score(n);
  for (int i = 0; i < n; ++i) {
    score[i] = score_of(i);
    if (score[i] >= best_score) {
      best_score = score[i];
      best = i;
    }
  }
  if (best < 0) return false;
  // Weighted suppression: the anchors over min_score overlapping the best one by more than 0.3, blended.
  BlazeFaceDetection top;
  decode(best, top);
  BlazeFaceDetection sum{};
  double weight = 0.0;
  for (int i = 0; i < n; ++i) {
    if (score[i] < min_score) continue;
    BlazeFaceDetection d;
    decode(i, d);
    if (i != best && iou(d.box, top.box) <= 0.3) continue;
    const double w = score[i];
    sum.box.x += w * d.box.x;
    sum.box.y += w * d.box.y;
    sum.box.width += w * d.box.width;
    sum.box.height += w * d.box.height;
    for (int k = 0; k < 6; ++k) sum.keypoints[k] += w * d.keypoints[k];
    weight += w;
  }
  out.box = cv::Rect2d(sum.box.x / weight, sum.box.y / weight, sum.box.width / weight, sum.box.height / weight);
  for (int k = 0; k < 6; ++k) out.keypoints[k] = sum.keypoints[k] / weight;
  out.score = best_score;
  return true;
}

}  // namespace gazelab
