// The pendulum swings with the period of theory, 2*pi*sqrt(L/g), within 1%, and its ball starts where the
// scenario puts it in the image.

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace gazelab {
namespace {

// Period from successive upward zero crossings of the joint angle, interpolated between physics steps.
double measured_period(double length, double amplitude_px) {
  StimulusSpec spec;
  spec.type = StimulusType::pendulum;
  spec.pendulum.length = length;
  spec.pendulum.amplitude_px = amplitude_px;
  auto world = test::make_world(spec);
  Stimuli stimuli(spec, 1);
  const Intrinsics K = Intrinsics::from_fovy(160, 120, world->camera_fovy(world->camera_id("left_eye")));
  stimuli.place(*world, world->camera_pose(world->camera_id("left_eye")), K);
  const int j = mj_name2id(world->model(), mjOBJ_JOINT, "pendulum");
  auto angle = [&] { return world->data()->qpos[world->model()->jnt_qposadr[j]]; };
  std::vector<double> crossings;
  double prev = angle();
  while (world->time() < 12.0) {
    const double t0 = world->time();
    world->step();
    const double now = angle();
    if (prev < 0.0 && now >= 0.0) crossings.push_back(t0 + (world->time() - t0) * (-prev) / (now - prev));
    prev = now;
  }
  EXPECT_GE(crossings.size(), 4u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(Pendulum, PeriodWithinOnePercentOfTheory) {
  // 2*pi*sqrt(L/g) is the small-swing period; a swing of theta0 lengthens it by about theta0^2/16, so the
  // amplitudes here keep theta0 near 16 deg (+0.5%): the shipped pendulum's 40 px at 1 m length.
  for (auto [length, amplitude_px] : {std::pair{0.5, 20.0}, std::pair{1.0, 40.0}, std::pair{2.0, 60.0}}) {
    const double theory = 2.0 * M_PI * std::sqrt(length / 9.81);
    const double period = measured_period(length, amplitude_px);
    SCOPED_TRACE("length " + std::to_string(length));
    EXPECT_NEAR(period, theory, 0.01 * theory);
  }
}

TEST(Pendulum, StartsAtTheRequestedPixelAmplitude) {
  StimulusSpec spec;
  spec.type = StimulusType::pendulum;
  spec.pendulum.amplitude_px = 40.0;
  auto world = test::make_world(spec);
  Stimuli stimuli(spec, 1);
  const int cam = world->camera_id("left_eye");
  const Intrinsics K = Intrinsics::from_fovy(160, 120, world->camera_fovy(cam));
  stimuli.place(*world, world->camera_pose(cam), K);
  const CameraPose pose = world->camera_pose(cam);
  const Eigen::Vector2d px = K.project(pose.rotation.transpose() * (stimuli.target_position(*world) - pose.position));
  EXPECT_NEAR(px.x(), K.cx + 40.0, 0.5);
  EXPECT_NEAR(stimuli.pendulum_period_theory(*world), 2.0 * M_PI * std::sqrt(1.0 / 9.81), 1e-3);
}

}  // namespace
}  // namespace gazelab
