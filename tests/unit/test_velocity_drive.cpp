// Velocity commands end to end: the DC velocity drive follows a velocity step within its acceleration limit and
// reads out through its encoder; the safety layer clamps rates to the URDF, stops at the range's ends, and zeroes
// stale velocity commands so the joint stops within the watchdog time.

#include <gtest/gtest.h>

#include <cmath>

#include "gazelab/core/units.hpp"
#include "gazelab/hw/safe_actuators.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

const HeadSpec& dc_head() {
  static const HeadSpec h = load_head(std::filesystem::path(GAZELAB_TEST_DATA) / "dc_head");
  return h;
}

std::unique_ptr<World> dc_world() {
  StimulusSpec none;
  none.type = StimulusType::none;
  return test::make_world(none, 0.001, dc_head());
}

// Steps the world for `seconds`, calling `each` before every step; returns the joint's velocity per step (rad/s).
template <class F>
std::vector<double> run(World& world, SimActuators& drives, double seconds, F each) {
  std::vector<double> v;
  const double end = world.time() + seconds;
  while (world.time() < end - 1e-9) {
    each();
    drives.advance();
    world.step();
    v.push_back(world.joint_velocity("yaw"));
  }
  return v;
}

TEST(DcVelocityDrive, FollowsAVelocityStepWithinItsAccelerationLimit) {
  auto world = dc_world();
  auto drives = test::drives(*world, dc_head());
  const double v = deg2rad(60.0), a = deg2rad(450.0);
  drives->write({{"yaw", CommandMode::velocity, v}});
  const auto trace = run(*world, *drives, 0.6, [] {});
  for (size_t k = 0; k < trace.size(); ++k) {
    const double t = 0.001 * static_cast<double>(k + 1);
    EXPECT_LE(trace[k], a * t + deg2rad(3.0)) << "faster than the acceleration limit at t = " << t;
  }
  // At v / a = 0.133 s it has reached the rate, and holds it.
  for (size_t k = 250; k < trace.size(); ++k) EXPECT_NEAR(trace[k], v, deg2rad(1.0)) << k;
  // The encoder reads in counts of 2 pi / 4096.
  const double count = 2.0 * M_PI / 4096.0;
  const double q = drives->read()[0].position;
  EXPECT_NEAR(std::remainder(q, count), 0.0, 1e-9);
  EXPECT_NEAR(q, world->joint_position("yaw"), count);
}

TEST(DcVelocityDrive, AHugeAccelerationLimitJumpsToTheRate) {
  // The twin: the same step without the acceleration limit is far above the a*t bound within 20 ms.
  auto world = dc_world();
  HeadSpec fast = dc_head();
  auto& o = std::any_cast<DcVelocityOptions&>(fast.joints[0].actuator_options);
  o.max_accel_deg_s2 = 1e6;
  auto drives = test::drives(*world, fast);
  drives->write({{"yaw", CommandMode::velocity, deg2rad(60.0)}});
  const auto trace = run(*world, *drives, 0.05, [] {});
  EXPECT_GT(trace[19], deg2rad(450.0) * 0.02 + deg2rad(3.0));
}

TEST(DcVelocityDrive, TakesPositionCommandsThroughItsVelocityLoop) {
  auto world = dc_world();
  auto drives = test::drives(*world, dc_head());
  drives->write({{"yaw", CommandMode::position, deg2rad(30.0)}});
  const auto trace = run(*world, *drives, 2.0, [] {});
  EXPECT_NEAR(world->joint_position("yaw"), deg2rad(30.0), deg2rad(0.2));
  for (double v : trace) EXPECT_LE(std::abs(v), deg2rad(90.0) + deg2rad(2.0));
}

struct Guarded {
  std::unique_ptr<World> world = dc_world();
  std::unique_ptr<SimActuators> drives = test::drives(*world, dc_head());
  SafeActuators safe{
      *drives, read_urdf_limits(dc_head().urdf), dc_head().joint_names(), {"yaw"}, [this] { return world->time(); }};
};

TEST(SafeVelocity, StaleVelocityCommandsStopTheJointWithinTheWatchdogTime) {
  Guarded g;
  g.safe.write({{"yaw", CommandMode::velocity, deg2rad(60.0)}});
  run(*g.world, *g.drives, 0.3, [&] { g.safe.tick(); });  // one command, then silence
  // Stale after 80 ms, and the drive decelerates from 60 deg/s at 450 deg/s^2 in 0.133 s: by 0.3 s it stands.
  EXPECT_TRUE(g.safe.stopped());
  EXPECT_NEAR(g.world->joint_velocity("yaw"), 0.0, deg2rad(0.5));
  EXPECT_LT(g.world->joint_position("yaw"), deg2rad(60.0) * (0.08 + 0.14));
}

// The turntable's rate sent once, or renewed every 20 ms, while the tilt servo is commanded every 20 ms.
double yaw_rate_after(bool renew) {
  Guarded g;
  int k = 0;
  run(*g.world, *g.drives, 0.4, [&] {
    if (k++ % 20 == 0) {
      std::vector<JointCommand> c{{"pitch", CommandMode::position, deg2rad(5.0)}};
      if (k == 1 || renew) c.push_back({"yaw", CommandMode::velocity, deg2rad(60.0)});
      g.safe.write(c);
    }
    g.safe.tick();
  });
  return g.world->joint_velocity("yaw");
}

TEST(SafeVelocity, ARateNotRenewedStopsWhileOtherJointsAreCommanded) {
  EXPECT_NEAR(yaw_rate_after(false), 0.0, deg2rad(0.5));
}

TEST(SafeVelocity, ARateRenewedAlongsideTheOtherJointsKeepsTurning) {
  EXPECT_NEAR(yaw_rate_after(true), deg2rad(60.0), deg2rad(1.0));
}

TEST(SafeVelocity, FreshVelocityCommandsKeepTheJointMoving) {
  // The twin: the same rate, repeated every 20 ms, keeps it turning.
  Guarded g;
  int k = 0;
  run(*g.world, *g.drives, 0.3, [&] {
    if (k++ % 20 == 0) g.safe.write({{"yaw", CommandMode::velocity, deg2rad(60.0)}});
    g.safe.tick();
  });
  EXPECT_FALSE(g.safe.stopped());
  EXPECT_NEAR(g.world->joint_velocity("yaw"), deg2rad(60.0), deg2rad(1.0));
}

TEST(SafeVelocity, RatesAreClampedToTheUrdfAndStopAtTheRangesEnd) {
  Guarded g;
  int k = 0;
  std::vector<double> v = run(*g.world, *g.drives, 2.0, [&] {
    if (k++ % 20 == 0) g.safe.write({{"yaw", CommandMode::velocity, deg2rad(500.0)}});
    g.safe.tick();
  });
  EXPECT_NEAR(g.safe.sent_velocity("yaw"), 1.570796, 1e-6);  // the URDF's 90 deg/s, not 500
  for (double x : v) EXPECT_LE(x, 1.570796 + deg2rad(2.0));
  // Driven at the limit for longer than the range takes: it stops near the upper end, not past it.
  v = run(*g.world, *g.drives, 1.5, [&] {
    if (k++ % 20 == 0) g.safe.write({{"yaw", CommandMode::velocity, deg2rad(90.0)}});
    g.safe.tick();
  });
  EXPECT_LE(g.world->joint_position("yaw"), 2.094395 + deg2rad(1.0));
  EXPECT_GT(g.world->joint_position("yaw"), 2.094395 - deg2rad(15.0));
  EXPECT_NEAR(v.back(), 0.0, deg2rad(1.0));
}

TEST(SafeVelocity, PositionWithSpeedRampsAtTheCommandedSpeed) {
  Guarded g;
  int k = 0;
  run(*g.world, *g.drives, 0.5, [&] {
    if (k++ % 20 == 0) g.safe.write({{"yaw", CommandMode::position_speed, deg2rad(40.0), deg2rad(20.0)}});
    g.safe.tick();
  });
  // 0.5 s at 20 deg/s: about 10 deg along, not the 40 deg a plain position command would ramp to at 90 deg/s.
  EXPECT_NEAR(rad2deg(g.safe.sent("yaw")), 10.0, 1.0);
  EXPECT_NEAR(rad2deg(g.world->joint_position("yaw")), 10.0, 2.5);
}

TEST(SafeVelocity, AModeTheJointLacksIsRefused) {
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  SafeActuators safe(*drives, read_urdf_limits(test::head().urdf), test::head().joint_names(), {},
                     [&] { return world->time(); });
  EXPECT_THROW(safe.write({{"neck_pan", CommandMode::velocity, 0.1}}), std::invalid_argument);
}

}  // namespace
}  // namespace gazelab
