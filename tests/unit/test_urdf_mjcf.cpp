// The hardware description (URDF, read with urdfdom) and the simulation model (MJCF) agree joint by joint.

#include <gtest/gtest.h>

#include "gazelab/core/error.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/hw/urdf_limits.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

TEST(UrdfMjcf, EveryJointHasTheSameLimitsAndSpeed) {
  const auto limits = read_urdf_limits(test::head().urdf);
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  const auto roles = world->joints();
  ASSERT_EQ(roles.size(), 9u);
  ASSERT_EQ(limits.size(), roles.size());
  for (const JointName& role : roles) {
    SCOPED_TRACE(role);
    ASSERT_TRUE(limits.count(role));
    const int j = world->joint_id(role);
    EXPECT_NEAR(limits.at(role).lower, world->model()->jnt_range[2 * j], 1e-5);
    EXPECT_NEAR(limits.at(role).upper, world->model()->jnt_range[2 * j + 1], 1e-5);
    EXPECT_TRUE(world->model()->jnt_limited[j]);
    const ServoModel& servo = drives->servo(role);
    EXPECT_NEAR(limits.at(role).velocity, servo.max_speed, 1e-5);
    EXPECT_GT(limits.at(role).effort, 0.0);
  }
}

TEST(UrdfMjcf, TableOneRangesCentredOnStraightAhead) {
  auto world = test::empty_world();
  const struct {
    JointName joint;
    double range_deg;
  } table1[] = {{"left_eye_pan", 42.8},   {"left_eye_tilt", 35.3}, {"right_eye_pan", 37.9},
                {"right_eye_tilt", 33.4}, {"neck_pan", 180.0},     {"neck_tilt", 40.2}};
  for (const auto& row : table1) {
    const int j = world->joint_id(row.joint);
    const double lo = world->model()->jnt_range[2 * j], hi = world->model()->jnt_range[2 * j + 1];
    EXPECT_NEAR(rad2deg(hi - lo), row.range_deg, 1e-6);
    EXPECT_NEAR(lo + hi, 0.0, 1e-9);
  }
}

// The rendered eyes sit where the model puts them: 65 mm apart (uc9.xml's eye bodies at y = +-32.5 mm, the mean
// human interpupillary distance), to a hundredth of a millimetre; a camera that slips in its body would not.
TEST(UrdfMjcf, EyesAreAHumanDistanceApart) {
  auto world = test::empty_world();
  const auto l = world->camera_pose(world->camera_id("left_eye")).position;
  const auto r = world->camera_pose(world->camera_id("right_eye")).position;
  EXPECT_NEAR((l - r).norm(), 0.065, 1e-5);
}

TEST(UrdfMjcf, UnreadableUrdfIsAConfigError) {
  const auto dir = test::scratch_dir("urdf");
  std::ofstream(dir / "bad.urdf") << "<robot name='x'><joint name='neck_pan'";
  EXPECT_THROW(read_urdf_limits(dir / "bad.urdf"), ConfigError);
  EXPECT_THROW(read_urdf_limits(dir / "missing.urdf"), ConfigError);
}

}  // namespace
}  // namespace gazelab
