// Gabor-jet disparity recovers known shifts of a textured image, to sub-pixel, within and beyond the grid step.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gazelab/vision/gabor_vergence.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

cv::Mat shifted(const cv::Mat& img, double dx, double dy) {
  cv::Mat out;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::warpAffine(img, out, m, img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

TEST(GaborVergence, RecoversKnownShifts) {
  cv::Mat face = cv::imread((data_dir() / "models/textures/face_astronaut.png").string());
  ASSERT_FALSE(face.empty());
  cv::resize(face, face, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  GaborVergence vergence;
  for (auto [dx, dy] : {std::pair{0.0, 0.0}, std::pair{1.4, 0.0}, std::pair{-2.6, 0.0}, std::pair{7.3, 0.0},
                        std::pair{-12.0, 0.0}, std::pair{3.0, 2.0}}) {
    SCOPED_TRACE("shift " + std::to_string(dx) + ", " + std::to_string(dy));
    const auto d = vergence.disparity(face, shifted(face, dx, dy));
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->x(), dx, 0.5);
    EXPECT_NEAR(d->y(), dy, 0.5);
  }
}

TEST(GaborVergence, BlankImagesGiveNoEstimate) {
  const cv::Mat blank(120, 160, CV_8UC3, cv::Scalar(90, 90, 90));
  GaborVergence vergence;
  EXPECT_FALSE(vergence.disparity(blank, blank).has_value());
}

TEST(GaborVergence, ScalesToTheImageResolution) {
  cv::Mat face = cv::imread((data_dir() / "models/textures/face_astronaut.png").string());
  cv::resize(face, face, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
  GaborVergence vergence;
  const auto d = vergence.disparity(face, shifted(face, 16.0, 0.0));  // 4 px at the 160-px processing width
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->x(), 16.0, 2.0);
}

}  // namespace
}  // namespace gazelab
