#pragma once
// Log-polar (retina-like) sampling of a Cartesian image by precomputed lookup tables, after Metta, Gasteratos &
// Sandini (eqs. 1-2, Fig. 2): a linear fovea inside, rings rho_i = rho0 * a^i outside it, each log-polar pixel the mean
// of the Cartesian pixels of its cell (receptive-field averaging, as robotology's logpolar library does).
//
// Geometry. rho is the distance of a pixel centre from the sampler's centre, theta its angle measured from +x towards
// +y in image coordinates (y down: clockwise on screen), in [0, 2 pi). Sector s holds theta in [2 pi s/N, 2 pi
// (s+1)/N). With F fovea rings out of R and outer radius rho_max:
//   - the log rings i = F..R-1 hold rho in [rho0 a^(i-F), rho0 a^(i-F+1)) (eq. 1: xi = log_a(rho / rho0) + F);
//   - a = 1 + 1/F and rho0 = rho_max / a^(R-F): the outer ring ends at rho_max and the fovea joins smoothly, i.e. the
//     linear fovea's ring width d = rho0 / F equals the first log ring's width rho0 (a - 1) (the paper gives neither
//     rho0 nor a; this is our choice);
//   - the fovea rings i = 0..F-1 hold rho in [i d, (i+1) d);
//   - with F = 0 there is no fovea: a = lambda = (1 + sin(pi/N)) / (1 - sin(pi/N)) (square cells), and pixels with
//     rho < rho0 are outside the map, as they are beyond rho_max.
// The cortical image has rows = rings (ring 0 the innermost, top row) and columns = sectors.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "gazelab/core/head.hpp"

namespace gazelab {

struct LogPolarOptions {
  int rings = 32;        // R; the paper's sub-sampled images are 32 x 64 = 2048 pixels (rings x sectors is our reading)
  int sectors = 64;      // N
  int fovea_rings = -1;  // F; -1: floor(lambda / (lambda - 1)), lambda = (1 + sin(pi/N)) / (1 - sin(pi/N)), as
                         // robotology's logpolar library (10 for N = 64); the paper gives no fovea size
  double rho_max_fraction = 1.0;  // outer radius as a fraction of min(width, height) / 2 (not in the paper)
  bool average = true;  // true: each cell is the mean of its pixels; false: point-sample the pixel nearest the cell's
                        // geometric centre (the aliasing twin, as cv::warpPolar does)
};

// The sensor layout a head's log-polar camera declares (head.yaml: rings, sectors, fovea_rings), the rest of
// `base` kept.
LogPolarOptions layout_of(const CameraSpec& camera, LogPolarOptions base = {});

struct LogPolarCell {
  int ring = 0;
  int sector = 0;
};

class LogPolarSampler {
 public:
  // For images of width x height, centred on the image centre ((W-1)/2, (H-1)/2).
  LogPolarSampler(int width, int height, LogPolarOptions options = {});
  LogPolarSampler(int width, int height, const Eigen::Vector2d& centre, LogPolarOptions options = {});

  // BGR CV_8UC3 of the sampler's size -> CV_8UC3, rows = rings, cols = sectors.
  cv::Mat to_cortical(const cv::Mat& bgr) const;
  void to_cortical(const cv::Mat& bgr, cv::Mat& cortical) const;  // reuses cortical's buffer
  // A cortical image (rings x sectors, any type) -> the Cartesian size: each pixel takes its cell's value, zero
  // outside.
  cv::Mat to_cartesian(const cv::Mat& cortical) const;

  // The cell holding a pixel position (nullopt outside the map); for pixel centres it agrees with the tables.
  std::optional<LogPolarCell> cell_of(const Eigen::Vector2d& pixel) const;
  // Centroid of the cell's pixels (Cartesian); for a cell holding no pixel centre, its geometric centre.
  Eigen::Vector2d cell_centre(int ring, int sector) const;
  // Number of pixel centres in the cell (0 for the tiny central cells that sample their nearest pixel instead).
  int cell_area(int ring, int sector) const;
  // Ring boundaries: ring i holds rho in [ring_inner_radius(i), ring_outer_radius(i)).
  double ring_inner_radius(int ring) const;
  double ring_outer_radius(int ring) const { return ring_inner_radius(ring + 1); }

  int rings() const { return options_.rings; }
  int sectors() const { return options_.sectors; }
  int fovea_rings() const { return fovea_; }
  double rho0() const { return rho0_; }
  double growth() const { return a_; }  // a
  double rho_max() const { return rho_max_; }
  cv::Size size() const { return {width_, height_}; }
  const Eigen::Vector2d& centre() const { return centre_; }
  const LogPolarOptions& options() const { return options_; }
  // Cell index (ring * sectors + sector) of every pixel, row-major, -1 outside the map.
  const std::vector<int>& table() const { return cell_of_pixel_; }

 private:
  int ring_of(double rho) const;
  int index(int ring, int sector) const;

  LogPolarOptions options_;
  int width_ = 0, height_ = 0;
  Eigen::Vector2d centre_;
  int fovea_ = 0;
  double rho_max_ = 0.0, rho0_ = 0.0, a_ = 1.0, log_a_ = 0.0, d_ = 0.0;
  // A run of consecutive pixels of one row in one cell: to_cortical sums runs, not single pixels (a row crosses a
  // cell boundary about every 5 pixels at 256 x 256).
  struct Run {
    int x = 0, length = 0, cell = 0;
  };
  std::vector<int> cell_of_pixel_;  // -1 outside
  std::vector<Run> runs_;
  std::vector<int> row_runs_;               // runs of row y: [row_runs_[y], row_runs_[y + 1])
  std::vector<int> span_begin_, span_end_;  // per row, the columns that can hold mapped pixels
  bool packed_ = true;                      // sums fit 21 bits a channel (rows and cells up to 8,000 pixels)
  std::vector<int> area_;
  std::vector<float> inverse_area_;
  std::vector<int> sample_;  // per cell, the pixel (y * W + x) nearest its geometric centre
  std::vector<Eigen::Vector2d> centroid_;
};

}  // namespace gazelab
