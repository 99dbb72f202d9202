#include "gazelab/vision/gabor_vergence.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace gazelab {

GaborVergence::GaborVergence(GaborVergenceOptions options) : options_(std::move(options)) {
  for (double lambda : options_.wavelengths) {
    const double sigma = 0.56 * lambda;  // about one octave of bandwidth
    const int r = static_cast<int>(std::ceil(2.5 * sigma));
    radius_ = std::max(radius_, r);
    for (int o = 0; o < options_.orientations; ++o) {
      const double theta = std::numbers::pi * o / options_.orientations;
      const cv::Size size(2 * r + 1, 2 * r + 1);
      cv::Mat even = cv::getGaborKernel(size, sigma, theta, lambda, 1.0, 0.0, CV_32F);
      cv::Mat odd = cv::getGaborKernel(size, sigma, theta, lambda, 1.0, std::numbers::pi / 2, CV_32F);
      even -= cv::mean(even)[0];  // no response to uniform brightness
      even_.push_back(even);
      odd_.push_back(odd);
      // OpenCV's kernel varies along x' = x cos(theta) + y sin(theta), with y down in image rows.
      k_.push_back(2.0 * std::numbers::pi / lambda * Eigen::Vector2d(std::cos(theta), std::sin(theta)));
    }
  }
}

GaborVergence::Jet GaborVergence::jet(const cv::Mat& gray, cv::Point at) const {
  Jet j;
  for (size_t i = 0; i < even_.size(); ++i) {
    const int r = even_[i].rows / 2;
    const cv::Mat patch = gray(cv::Rect(at.x - r, at.y - r, 2 * r + 1, 2 * r + 1));
    const double re = patch.dot(even_[i]);
    const double im = patch.dot(odd_[i]);
    j.magnitude.push_back(std::hypot(re, im));
    j.phase.push_back(std::atan2(im, re));
  }
  return j;
}

std::optional<Eigen::Vector2d> GaborVergence::disparity(const cv::Mat& left_bgr, const cv::Mat& right_bgr) {
  const cv::Size size(options_.width, options_.height);
  auto prepare = [&](const cv::Mat& bgr) {
    cv::Mat g, f;
    cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
    if (g.size() != size) cv::resize(g, g, size, 0, 0, cv::INTER_AREA);
    g.convertTo(f, CV_32F, 1.0 / 255.0);
    return f;
  };
  const cv::Mat left = prepare(left_bgr), right = prepare(right_bgr);
  const cv::Point centre(options_.width / 2, options_.height / 2);
  similarity_ = 0.0;
  cv::Scalar mean, stddev;
  cv::meanStdDev(left(cv::Rect(centre.x - radius_, centre.y - radius_, 2 * radius_ + 1, 2 * radius_ + 1)), mean,
                 stddev);
  if (stddev[0] < 1.0 / 255.0) return std::nullopt;  // a blank centre carries no disparity
  const Jet ref = jet(left, centre);
  double ref_norm = 0;
  for (double m : ref.magnitude) ref_norm += m * m;

  // Each grid point's jet is compared with the reference after its own phase-estimated displacement (Wiskott's
  // phase-sensitive similarity): magnitudes alone also match the background's repeating texture. Phases follow
  // phi(p) = phi0 - k.p for a correlation response, and the right image holds the left one shifted by s, so
  // phi_left(c) - phi_right(g) = k . ((g - c) - s): s - (g - c) comes from weighted least squares.
  Eigen::Vector2d best_shift = Eigen::Vector2d::Zero();
  for (int gy = -options_.grid_half_y; gy <= options_.grid_half_y; ++gy)
    for (int gx = -options_.grid_half_x; gx <= options_.grid_half_x; ++gx) {
      const cv::Point p = centre + cv::Point(gx, gy) * options_.grid_step;
      if (p.x - radius_ < 0 || p.y - radius_ < 0 || p.x + radius_ >= right.cols || p.y + radius_ >= right.rows)
        continue;
      const Jet j = jet(right, p);
      Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
      Eigen::Vector2d b = Eigen::Vector2d::Zero();
      double norm = 0;
      std::vector<double> dphi(k_.size());
      for (size_t i = 0; i < k_.size(); ++i) {
        const double w = ref.magnitude[i] * j.magnitude[i];
        dphi[i] = std::remainder(ref.phase[i] - j.phase[i], 2.0 * std::numbers::pi);
        A += w * k_[i] * k_[i].transpose();
        b += w * k_[i] * dphi[i];
        norm += j.magnitude[i] * j.magnitude[i];
      }
      if (norm <= 0 || std::abs(A.determinant()) < 1e-12) continue;
      Eigen::Vector2d refine = -A.ldlt().solve(b);
      // Trust the phase only within the grid spacing; beyond it the neighbouring grid point answers.
      if (refine.norm() > options_.grid_step) refine *= options_.grid_step / refine.norm();
      double s = 0;
      for (size_t i = 0; i < k_.size(); ++i)
        s += ref.magnitude[i] * j.magnitude[i] * std::cos(dphi[i] + k_[i].dot(refine));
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
