#include "gazelab/vision/gabor_vergence.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace gazelab {

GaborVergence::GaborVergence(GaborVergenceOptions options) : options_(std::move(options)) {
  for (double lambda : options_.wavelengths) {
    const double sigma = 0.56 * lambda;  // about one octave of bandwidth
    const int r = static_cast<int>(std::ceil(2.5 * sigma));
    const int n = 2 * r + 1;
    radius_ = std::max(radius_, r);
    Bank& bank = banks_.emplace_back(Bank{r, RowMajor(2 * options_.orientations, n * n)});
    for (int o = 0; o < options_.orientations; ++o) {
      const double theta = std::numbers::pi * o / options_.orientations;
      const cv::Size size(n, n);
      cv::Mat even = cv::getGaborKernel(size, sigma, theta, lambda, 1.0, 0.0, CV_32F);
      cv::Mat odd = cv::getGaborKernel(size, sigma, theta, lambda, 1.0, std::numbers::pi / 2, CV_32F);
      even -= cv::mean(even)[0];  // no response to uniform brightness
      bank.kernels.row(2 * o) = Eigen::Map<const Eigen::RowVectorXf>(even.ptr<float>(), n * n);
      bank.kernels.row(2 * o + 1) = Eigen::Map<const Eigen::RowVectorXf>(odd.ptr<float>(), n * n);
      // OpenCV's kernel varies along x' = x cos(theta) + y sin(theta), with y down in image rows.
      k_.push_back(2.0 * std::numbers::pi / lambda * Eigen::Vector2d(std::cos(theta), std::sin(theta)));
    }
  }
}

void GaborVergence::jets(const cv::Mat& gray, const std::vector<cv::Point>& at, Scratch& scratch,
                         Eigen::MatrixXd& magnitude, Eigen::MatrixXd& phase) {
  const auto points = static_cast<Eigen::Index>(at.size());
  magnitude.resize(static_cast<Eigen::Index>(k_.size()), points);
  phase.resize(magnitude.rows(), points);
  scratch.patches.resize(banks_.size());
  scratch.responses.resize(banks_.size());
  Eigen::Index row = 0;
  for (size_t b = 0; b < banks_.size(); ++b) {
    const Bank& bank = banks_[b];
    Eigen::MatrixXf& patches = scratch.patches[b];
    Eigen::MatrixXf& responses = scratch.responses[b];
    const int n = 2 * bank.radius + 1;
    patches.resize(n * n, points);
    for (Eigen::Index p = 0; p < points; ++p) {
      float* column = patches.col(p).data();
      for (int y = 0; y < n; ++y) {
        const float* src = gray.ptr<float>(at[p].y - bank.radius + y) + (at[p].x - bank.radius);
        std::copy(src, src + n, column + static_cast<ptrdiff_t>(y) * n);
      }
    }
    responses.resize(bank.kernels.rows(), points);
    responses.noalias() = bank.kernels * patches;
    for (Eigen::Index o = 0; o < options_.orientations; ++o, ++row)
      for (Eigen::Index p = 0; p < points; ++p) {
        const double re = responses(2 * o, p), im = responses(2 * o + 1, p);
        magnitude(row, p) = std::hypot(re, im);
        phase(row, p) = std::atan2(im, re);
      }
  }
}

std::optional<Eigen::Vector2d> GaborVergence::disparity(const cv::Mat& left_bgr, const cv::Mat& right_bgr) {
  const cv::Size size(options_.width, options_.height);
  auto prepare = [&](const cv::Mat& bgr, int i) -> const cv::Mat& {
    cv::cvtColor(bgr, gray_[i], cv::COLOR_BGR2GRAY);
    const cv::Mat* g = &gray_[i];
    if (g->size() != size) {
      cv::resize(*g, small_[i], size, 0, 0, cv::INTER_AREA);
      g = &small_[i];
    }
    g->convertTo(float_[i], CV_32F, 1.0 / 255.0);
    return float_[i];
  };
  const cv::Mat& left = prepare(left_bgr, 0);
  const cv::Mat& right = prepare(right_bgr, 1);
  const cv::Point centre(options_.width / 2, options_.height / 2);
  similarity_ = 0.0;
  cv::Scalar mean, stddev;
  cv::meanStdDev(left(cv::Rect(centre.x - radius_, centre.y - radius_, 2 * radius_ + 1, 2 * radius_ + 1)), mean,
                 stddev);
  if (stddev[0] < 1.0 / 255.0) return std::nullopt;  // a blank centre carries no disparity
  grid_.assign(1, centre);
  jets(left, grid_, ref_scratch_, ref_magnitude_, ref_phase_);
  const auto ref_magnitude = ref_magnitude_.col(0), ref_phase = ref_phase_.col(0);
  const double ref_norm = ref_magnitude.squaredNorm();

  // Each grid point's jet is compared with the reference after its own phase-estimated displacement (Wiskott's
  // phase-sensitive similarity): magnitudes alone also match the background's repeating texture. Phases follow
  // phi(p) = phi0 - k.p for a correlation response, and the right image holds the left one shifted by s, so
  // phi_left(c) - phi_right(g) = k . ((g - c) - s): s - (g - c) comes from weighted least squares.
  grid_.clear();
  for (int gy = -options_.grid_half_y; gy <= options_.grid_half_y; ++gy)
    for (int gx = -options_.grid_half_x; gx <= options_.grid_half_x; ++gx) {
      const cv::Point p = centre + cv::Point(gx, gy) * options_.grid_step;
      if (p.x - radius_ >= 0 && p.y - radius_ >= 0 && p.x + radius_ < right.cols && p.y + radius_ < right.rows)
        grid_.push_back(p);
    }
  jets(right, grid_, grid_scratch_, magnitude_, phase_);
  Eigen::Vector2d best_shift = Eigen::Vector2d::Zero();
  const size_t count = k_.size();
  Eigen::VectorXd& dphi = dphi_;
  dphi.resize(static_cast<Eigen::Index>(count));
  for (size_t g = 0; g < grid_.size(); ++g) {
    const cv::Point p = grid_[g];
    const auto magnitude = magnitude_.col(static_cast<Eigen::Index>(g));
    const auto phase = phase_.col(static_cast<Eigen::Index>(g));
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < count; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      const double w = ref_magnitude(j) * magnitude(j);
      dphi(j) = std::remainder(ref_phase(j) - phase(j), 2.0 * std::numbers::pi);
      A += w * k_[i] * k_[i].transpose();
      b += w * k_[i] * dphi(j);
    }
    const double norm = magnitude.squaredNorm();
    if (norm <= 0 || std::abs(A.determinant()) < 1e-12) continue;
    Eigen::Vector2d refine = -A.ldlt().solve(b);
    // Trust the phase only within the grid spacing; beyond it the neighbouring grid point answers.
    if (refine.norm() > options_.grid_step) refine *= options_.grid_step / refine.norm();
    double s = 0;
    for (size_t i = 0; i < count; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      s += ref_magnitude(j) * magnitude(j) * std::cos(dphi(j) + k_[i].dot(refine));
    }
    s /= std::sqrt(norm * ref_norm);
    if (s > similarity_) {
      similarity_ = s;
      best_shift = Eigen::Vector2d(p.x - centre.x, p.y - centre.y) + refine;
    }
  }
  if (similarity_ < options_.min_similarity) return std::nullopt;
  const Eigen::Vector2d shift = best_shift;
  const double sx = static_cast<double>(right_bgr.cols) / options_.width;
  const double sy = static_cast<double>(right_bgr.rows) / options_.height;
  return Eigen::Vector2d(shift.x() * sx, shift.y() * sy);
}

}  // namespace gazelab
