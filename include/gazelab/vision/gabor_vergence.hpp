#pragma once
// Phase-based binocular disparity from Gabor jets (after Theimer & Mallot 1994, extended as in Kim, Lau & Triesch):
// the jet at the left image's centre is compared with a grid of jets in the right image; the best-matching grid
// point gives a coarse shift and the jets' phase differences refine it to sub-pixel.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace gazelab {

struct GaborVergenceOptions {
  // px at the processing resolution; short enough that a 10 px ball, not the background, fills the jet
  std::vector<double> wavelengths{6.0, 8.0, 12.0};
  int orientations = 4;
  int width = 160;  // processing resolution; images are resized to it
  int height = 120;
  int grid_step = 3;    // px between grid jets
  int grid_half_x = 8;  // grid jets either side of the centre, horizontally
  int grid_half_y = 2;
  double min_similarity = 0.9;  // below: no estimate
};

class GaborVergence {
 public:
  explicit GaborVergence(GaborVergenceOptions options = {});

  // Where the left image's centre appears in the right image, relative to the right image's centre, in pixels
  // of the right image as given. None when no grid jet matches well enough.
  std::optional<Eigen::Vector2d> disparity(const cv::Mat& left_bgr, const cv::Mat& right_bgr);
  double similarity() const { return similarity_; }

 private:
  struct Jet {
    std::vector<double> magnitude, phase;
  };
  Jet jet(const cv::Mat& gray, cv::Point at) const;

  GaborVergenceOptions options_;
  std::vector<cv::Mat> even_, odd_;  // kernels, CV_32F
  std::vector<Eigen::Vector2d> k_;   // wave vectors (rad/px)
  int radius_ = 0;
  double similarity_ = 0.0;
};

}  // namespace gazelab
