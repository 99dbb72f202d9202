// Log-polar sampling: uniform in, uniform out; a bright square lights the cell cell_of() names; cells average their
// receptive field (a 1-px checkerboard gives grey, the point-sampling twin gives black and white); rings grow by a
// outside the fovea; the round trip is close in the fovea.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "gazelab/vision/logpolar.hpp"

namespace gazelab {
namespace {

constexpr int kSize = 256;

TEST(LogPolar, DefaultGeometryFollowsTheOptions) {
  const LogPolarSampler lp(kSize, kSize);
  EXPECT_EQ(lp.rings(), 32);
  EXPECT_EQ(lp.sectors(), 64);
  // lambda = (1 + sin(pi/64)) / (1 - sin(pi/64)) = 1.103..., floor(lambda / (lambda - 1)) = 10.
  EXPECT_EQ(lp.fovea_rings(), 10);
  EXPECT_DOUBLE_EQ(lp.rho_max(), kSize / 2.0);
  EXPECT_NEAR(lp.ring_outer_radius(lp.rings() - 1), lp.rho_max(), 1e-9);
  EXPECT_EQ(lp.to_cortical(cv::Mat(kSize, kSize, CV_8UC3, cv::Scalar::all(0))).size(), cv::Size(64, 32));
}

TEST(LogPolar, UniformImageStaysUniform) {
  const LogPolarSampler lp(320, 240);
  const cv::Scalar colour(30, 140, 220);
  const cv::Mat cortical = lp.to_cortical(cv::Mat(240, 320, CV_8UC3, colour));
  ASSERT_EQ(cortical.type(), CV_8UC3);
  ASSERT_EQ(cortical.rows, 32);
  ASSERT_EQ(cortical.cols, 64);
  for (int r = 0; r < cortical.rows; ++r)
    for (int s = 0; s < cortical.cols; ++s)
      for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(cortical.at<cv::Vec3b>(r, s)[ch], colour[ch]) << r << "," << s;
}

TEST(LogPolar, BrightSquareLightsTheCellThatCellOfNames) {
  const LogPolarSampler lp(kSize, kSize);
  // Squares at known places, each larger than twice the cell there, so the cell holding the square's centre lies in it.
  for (const auto& [cx, cy, half] : {std::tuple{160, 100, 6}, std::tuple{60, 200, 12}, std::tuple{130, 128, 3}}) {
    SCOPED_TRACE("square at " + std::to_string(cx) + "," + std::to_string(cy));
    cv::Mat img(kSize, kSize, CV_8UC3, cv::Scalar::all(0));
    cv::rectangle(img, cv::Point(cx - half, cy - half), cv::Point(cx + half, cy + half), cv::Scalar::all(255),
                  cv::FILLED);
    const auto cell = lp.cell_of(Eigen::Vector2d(cx, cy));
    ASSERT_TRUE(cell.has_value());
    const cv::Mat cortical = lp.to_cortical(img);
    EXPECT_EQ(cortical.at<cv::Vec3b>(cell->ring, cell->sector)[1], 255);
    const Eigen::Vector2d c = lp.cell_centre(cell->ring, cell->sector);
    EXPECT_LE(std::abs(c.x() - cx), half);
    EXPECT_LE(std::abs(c.y() - cy), half);
    // Cells whose centroid is well away from the square stay dark.
    for (int r = 0; r < lp.rings(); ++r)
      for (int s = 0; s < lp.sectors(); ++s) {
        const Eigen::Vector2d o = lp.cell_centre(r, s);
        const bool far = std::abs(o.x() - cx) > 3 * half + 20 || std::abs(o.y() - cy) > 3 * half + 20;
        if (lp.cell_area(r, s) > 0 && far) {
          ASSERT_EQ(cortical.at<cv::Vec3b>(r, s)[1], 0) << r << "," << s;
        }
      }
  }
}

TEST(LogPolar, SectorsRunFromPlusXTowardsPlusY) {
  const LogPolarSampler lp(kSize, kSize);
  const Eigen::Vector2d c = lp.centre();
  const double rho = 80.0, step = 2.0 * std::numbers::pi / lp.sectors();
  for (int s = 0; s < lp.sectors(); ++s) {
    const double theta = (s + 0.5) * step;
    const auto cell = lp.cell_of(c + rho * Eigen::Vector2d(std::cos(theta), std::sin(theta)));
    ASSERT_TRUE(cell.has_value());
    EXPECT_EQ(cell->sector, s);
  }
  // +y is down in the image: a point below the centre lies a quarter turn on.
  EXPECT_EQ(lp.cell_of(c + Eigen::Vector2d(0.0, rho))->sector, lp.sectors() / 4);
  EXPECT_FALSE(lp.cell_of(c + Eigen::Vector2d(lp.rho_max() + 1.0, 0.0)).has_value());
}

// Mean grey of the peripheral cells of a 1-px checkerboard, and the largest deviation from mid-grey.
std::pair<double, double> checkerboard_grey(const LogPolarSampler& lp, int min_area) {
  cv::Mat board(kSize, kSize, CV_8UC3);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) board.at<cv::Vec3b>(y, x) = cv::Vec3b::all((x + y) % 2 ? 255 : 0);
  const cv::Mat cortical = lp.to_cortical(board);
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (int r = 0; r < lp.rings(); ++r)
    for (int s = 0; s < lp.sectors(); ++s) {
      if (lp.cell_area(r, s) < min_area) continue;
      const double v = cortical.at<cv::Vec3b>(r, s)[0];
      sum += v;
      worst = std::max(worst, std::abs(v - 127.5));
      ++n;
    }
  return {sum / n, worst};
}

TEST(LogPolar, CellsAverageTheirReceptiveField) {
  // A cell of n pixels of a checkerboard holds n/2 white ones, give or take its boundary's parity imbalance, which is
  // a few pixels: with n >= 40 the grey stays within 255 * 4/40 of mid-grey.
  const int min_area = 40;
  const double tolerance = 255.0 * 4 / min_area;
  const auto [mean, worst] = checkerboard_grey(LogPolarSampler(kSize, kSize), min_area);
  EXPECT_NEAR(mean, 127.5, 3.0);
  EXPECT_LE(worst, tolerance);

  // Twin: point sampling (no receptive field) gives black or white cells, and fails the same check.
  LogPolarOptions point;
  point.average = false;
  const auto [point_mean, point_worst] = checkerboard_grey(LogPolarSampler(kSize, kSize, point), min_area);
  EXPECT_GT(point_worst, tolerance);
  EXPECT_NEAR(point_worst, 127.5, 0.01);
}

TEST(LogPolar, RingsGrowGeometricallyOutsideTheFovea) {
  const LogPolarSampler lp(kSize, kSize);
  const int F = lp.fovea_rings();
  const double a = lp.growth();
  EXPECT_NEAR(lp.ring_inner_radius(F), lp.rho0(), 1e-12);
  for (int i = F; i + 1 < lp.rings(); ++i) EXPECT_NEAR(lp.ring_outer_radius(i + 1) / lp.ring_outer_radius(i), a, 1e-12);
  // The fovea is linear, and its ring width equals the first log ring's width (a smooth join).
  for (int i = 0; i < F; ++i) EXPECT_NEAR(lp.ring_outer_radius(i) - lp.ring_inner_radius(i), lp.rho0() / F, 1e-12);
  EXPECT_NEAR(lp.ring_outer_radius(F) - lp.ring_inner_radius(F), lp.rho0() / F, 1e-12);
  // Measured on the pixels: a cell's centroid distance grows by a from ring to ring (annular sectors are similar
  // figures), to within pixel quantisation in the outer rings.
  const Eigen::Vector2d c = lp.centre();
  for (int i = F + 8; i + 1 < lp.rings(); ++i) {
    double inner = 0.0, outer = 0.0;
    for (int s = 0; s < lp.sectors(); ++s) {
      inner += (lp.cell_centre(i, s) - c).norm();
      outer += (lp.cell_centre(i + 1, s) - c).norm();
    }
    EXPECT_NEAR(outer / inner, a, 0.01) << "ring " << i;
  }
  // Pixels on either side of a ring boundary map to the rings on either side.
  for (int i = 1; i < lp.rings(); ++i) {
    const double b = lp.ring_inner_radius(i);
    EXPECT_EQ(lp.cell_of(c + Eigen::Vector2d(b + 1e-6, 0.0))->ring, i);
    EXPECT_EQ(lp.cell_of(c + Eigen::Vector2d(b - 1e-6, 0.0))->ring, i - 1);
  }
}

TEST(LogPolar, WithoutAFoveaRingsAreSquareAndTheCentreIsBlind) {
  LogPolarOptions o;
  o.fovea_rings = 0;
  const LogPolarSampler lp(kSize, kSize, o);
  const double s = std::sin(std::numbers::pi / lp.sectors());
  EXPECT_NEAR(lp.growth(), (1 + s) / (1 - s), 1e-12);
  EXPECT_NEAR(lp.rho0() * std::pow(lp.growth(), lp.rings()), lp.rho_max(), 1e-9);
  EXPECT_FALSE(lp.cell_of(lp.centre()).has_value());
  EXPECT_EQ(lp.cell_of(lp.centre() + Eigen::Vector2d(lp.rho0() + 1e-6, 0.0))->ring, 0);
  const cv::Scalar colour(10, 20, 30);
  const cv::Mat cortical = lp.to_cortical(cv::Mat(kSize, kSize, CV_8UC3, colour));
  EXPECT_EQ(cortical.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
  EXPECT_EQ(cortical.at<cv::Vec3b>(lp.rings() - 1, lp.sectors() - 1), cv::Vec3b(10, 20, 30));
}

TEST(LogPolar, RoundTripIsCloseInTheFovea) {
  const LogPolarSampler lp(kSize, kSize);
  cv::Mat smooth(kSize, kSize, CV_8UC3);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      smooth.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(128 + 60 * std::sin(x / 20.0)),
                                             cv::saturate_cast<uchar>(128 + 60 * std::cos(y / 25.0)),
                                             cv::saturate_cast<uchar>(100 + 0.3 * (x + y)));
  const cv::Mat back = lp.to_cartesian(lp.to_cortical(smooth));
  ASSERT_EQ(back.size(), smooth.size());
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if ((Eigen::Vector2d(x, y) - lp.centre()).norm() >= lp.rho0()) continue;
      for (int ch = 0; ch < 3; ++ch) {
        const double e = std::abs(double(back.at<cv::Vec3b>(y, x)[ch]) - smooth.at<cv::Vec3b>(y, x)[ch]);
        sum += e;
        worst = std::max(worst, e);
        ++n;
      }
    }
  // Fovea cells are at most a couple of pixels across; the image changes by at most 3 grey levels a pixel.
  EXPECT_LT(sum / n, 1.5);
  EXPECT_LE(worst, 6.0);
  // Outside the map the inverse is black.
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
}

}  // namespace
}  // namespace gazelab
