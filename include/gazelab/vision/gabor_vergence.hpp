#pragma once
// Phase-based binocular disparity from Gabor jets (after Theimer & Mallot 1994, extended as in Kim, Lau & Triesch):
// the jet at the left image's centre is compared with a grid of jets in the right image; the best-matching grid
// point gives a coarse shift and the jets' phase differences refine it to sub-pixel.

#include <Eigen/Core>
#include <array>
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
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // One wavelength's kernels, all of one size: rows 2o and 2o + 1 are orientation o's even and odd kernels, each
  // flattened row by row.
  struct Bank {
    int radius = 0;
    RowMajor kernels;
  };
  // The jets at many points at once: each bank's patches side by side (one column each) times its kernels, one
  // matrix product per wavelength instead of a dot product per kernel and point. Jet j of point p: magnitude
  // (j, p), phase (j, p), j in (wavelength, orientation) order.
  // Each bank's patches and responses, kept from frame to frame (one set for the reference, one for the grid) so
  // that no frame after the first allocates.
  struct Scratch {
    std::vector<Eigen::MatrixXf> patches, responses;
  };
  void jets(const cv::Mat& gray, const std::vector<cv::Point>& at, Scratch& scratch, Eigen::MatrixXd& magnitude,
            Eigen::MatrixXd& phase);

  GaborVergenceOptions options_;
  std::vector<Bank> banks_;
  std::vector<Eigen::Vector2d> k_;  // wave vectors (rad/px)
  int radius_ = 0;
  double similarity_ = 0.0;
  // Reused from frame to frame: no allocation once the first frame has sized them.
  cv::Mat gray_[2], small_[2], float_[2];
  Scratch ref_scratch_, grid_scratch_;
  Eigen::MatrixXd ref_magnitude_, ref_phase_, magnitude_, phase_;
  Eigen::VectorXd dphi_;
  std::vector<cv::Point> grid_;
};

}  // namespace gazelab
