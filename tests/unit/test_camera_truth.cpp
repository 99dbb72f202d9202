// The rendered ball's centroid lands on its ground-truth pixel: rendering, camera intrinsics and the truth
// projection agree, for both eyes, at several head poses and two resolutions.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "gazelab/core/units.hpp"
#include "gazelab/sim/sim_cameras.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

struct Pose {
  double neck_pan, neck_tilt, left_pan, left_tilt, right_pan, right_tilt;  // degrees
};

// The tennis ball's felt colour, whatever the shading: yellow-green hue, strongly saturated.
cv::Mat ball_mask(const cv::Mat& bgr) {
  cv::Mat hsv, mask;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(28, 110, 60), cv::Scalar(48, 255, 255), mask);
  return mask;
}

void check_resolution(int width, int height) {
  StimulusSpec spec;
  spec.type = StimulusType::step;
  spec.step.distance = 0.56;
  spec.step.offset_px = {0.0, 0.0};
  auto world = test::make_world(spec);
  Stimuli stimuli(spec, 1);
  SimCameras cameras(*world, {"left_eye", "right_eye"}, width, height,
                     [&]() -> std::optional<Eigen::Vector3d> { return stimuli.target_position(*world); });
  stimuli.place(*world, world->camera_pose(world->camera_id("left_eye")), cameras.intrinsics(0));

  const Pose poses[] = {
      {0, 0, 0, 0, 0, 0},    {6, 0, 0, 0, 0, 0},      {-8, 4, 3, -2, 3, -2},
      {0, -6, -5, 4, -5, 4}, {0, 0, -3.3, 0, 3.3, 0}, {10, 3, -12, -5, -8, -5},
  };
  int checked = 0;
  for (const Pose& p : poses) {
    world->set_joint_position("neck_pan", deg2rad(p.neck_pan));
    world->set_joint_position("neck_tilt", deg2rad(p.neck_tilt));
    world->set_joint_position("left_eye_pan", deg2rad(p.left_pan));
    world->set_joint_position("left_eye_tilt", deg2rad(p.left_tilt));
    world->set_joint_position("right_eye_pan", deg2rad(p.right_pan));
    world->set_joint_position("right_eye_tilt", deg2rad(p.right_tilt));
    world->forward();
    const auto frames = cameras.grab(0.0);
    ASSERT_EQ(frames.size(), 2u);
    for (const Frame& f : frames) {
      SCOPED_TRACE(f.camera + " at " + std::to_string(width) + "x" + std::to_string(height) + ", pose neck " +
                   std::to_string(p.neck_pan) + "/" + std::to_string(p.neck_tilt));
      ASSERT_EQ(f.image.cols, width);
      ASSERT_EQ(f.image.rows, height);
      ASSERT_TRUE(f.truth.has_value());
      const Eigen::Vector2d truth = f.truth->pixel;
      // The pose list keeps the ball in the central half of the image.
      ASSERT_GT(truth.x(), width / 4.0);
      ASSERT_LT(truth.x(), 3.0 * width / 4.0);
      ASSERT_GT(truth.y(), height / 4.0);
      ASSERT_LT(truth.y(), 3.0 * height / 4.0);
      EXPECT_TRUE(f.truth->in_view);

      const cv::Mat mask = ball_mask(f.image);
      const cv::Moments m = cv::moments(mask, true);
      // A 67 mm ball at 0.56 m spans about 10 px at 160x120: check the segmentation found it whole.
      const double expected_diameter = 2.0 * 0.0335 / f.truth->depth * f.K.fx;
      const double found_diameter = 2.0 * std::sqrt(m.m00 / M_PI);
      ASSERT_NEAR(found_diameter, expected_diameter, 0.2 * expected_diameter);
      const Eigen::Vector2d centroid(m.m10 / m.m00, m.m01 / m.m00);
      EXPECT_NEAR(centroid.x(), truth.x(), 1.0);
      EXPECT_NEAR(centroid.y(), truth.y(), 1.0);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12);
}

TEST(CameraTruth, BallCentroidMatchesTruthAt160x120) { check_resolution(160, 120); }
TEST(CameraTruth, BallCentroidMatchesTruthAt640x480) { check_resolution(640, 480); }

TEST(CameraTruth, IntrinsicsFollowTheHundredDegreeDiagonal) {
  auto world = test::empty_world();
  const Intrinsics K = Intrinsics::from_fovy(640, 480, world->camera_fovy(world->camera_id("left_eye")));
  const double half_diagonal = std::hypot(320.0, 240.0);
  EXPECT_NEAR(2.0 * rad2deg(std::atan(half_diagonal / K.fx)), 100.0, 0.01);
  EXPECT_DOUBLE_EQ(K.cx, 319.5);
  EXPECT_DOUBLE_EQ(K.cy, 239.5);
}

TEST(CameraTruth, TargetBehindTheEyeIsNotInView) {
  StimulusSpec spec;
  spec.type = StimulusType::step;
  auto world = test::make_world(spec);
  Stimuli stimuli(spec, 1);
  SimCameras cameras(*world, {"left_eye"}, 160, 120);
  stimuli.place(*world, world->camera_pose(world->camera_id("left_eye")), cameras.intrinsics(0));
  const CameraPose pose = world->camera_pose(world->camera_id("left_eye"));
  const Eigen::Vector3d behind = pose.position - 0.5 * pose.rotation.col(2);
  EXPECT_FALSE(cameras.truth_of(0, behind).in_view);
  const Eigen::Vector3d far_left = pose.position + pose.rotation * Eigen::Vector3d(-2.0, 0.0, 1.0);
  EXPECT_FALSE(cameras.truth_of(0, far_left).in_view);
}

TEST(EglContext, DeviceEnumerationAndSurfacelessFallbackBothRender) {
  StimulusSpec spec;
  spec.type = StimulusType::step;
  spec.step.offset_px = {0.0, 0.0};
  std::vector<std::string> descriptions;
  for (const char* mode : {"device", "surfaceless"}) {
    setenv("GAZELAB_EGL", mode, 1);
    auto world = test::make_world(spec);
    Stimuli stimuli(spec, 1);
    SimCameras cameras(*world, {"left_eye"}, 160, 120,
                       [&]() -> std::optional<Eigen::Vector3d> { return stimuli.target_position(*world); });
    stimuli.place(*world, world->camera_pose(world->camera_id("left_eye")), cameras.intrinsics(0));
    const Frame f = cameras.render(0, 0.0);
    const cv::Moments m = cv::moments(ball_mask(f.image), true);
    ASSERT_GT(m.m00, 40.0) << mode;
    EXPECT_NEAR(m.m10 / m.m00, f.truth->pixel.x(), 1.0) << mode;
    descriptions.push_back(cameras.context_description());
  }
  unsetenv("GAZELAB_EGL");
  EXPECT_NE(descriptions[1].find("surfaceless"), std::string::npos) << descriptions[1];
  EXPECT_NE(descriptions[0], descriptions[1]);
}

TEST(CameraTruth, ResolutionAboveTheOffscreenBufferIsRefused) {
  auto world = test::empty_world();
  EXPECT_THROW(SimCameras(*world, {"left_eye"}, 1280, 960), std::invalid_argument);
}

}  // namespace
}  // namespace gazelab
