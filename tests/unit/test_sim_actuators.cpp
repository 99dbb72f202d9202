// The simulated servos: tick quantisation through the linkage, reaching the target within one tick, the slew
// limit, eye saccades as fast as Fig. 2 and a slower neck, and one update per servo per serial cycle.

#include <gtest/gtest.h>

#include <cmath>

#include "gazelab/core/units.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

struct StepResponse {
  double final_position = 0.0;  // rad
  double peak_speed = 0.0;      // rad/s
  double onset = -1.0;          // s, first motion beyond 0.1 deg
  double arrival = -1.0;        // s, first time within one tick of the final position (after the onset)
};

StepResponse step(JointName role, double from, double to, double duration = 1.0) {
  auto world = test::empty_world();
  world->set_joint_position(role, from);
  world->forward();
  auto drives = test::drives(*world);
  SimActuators& servos = *drives;
  const ServoModel& model = servos.servo(role);
  servos.write({{role, CommandMode::position, to}});
  const double tick_q = model.joint_of_tick(model.tick_of_joint(to));
  StepResponse r;
  std::vector<std::pair<double, double>> trace;
  while (world->time() < duration) {
    servos.advance();
    world->step();
    const double q = world->joint_position(role);
    trace.emplace_back(world->time(), q);
    r.peak_speed = std::max(r.peak_speed, std::abs(world->joint_velocity(role)));
    if (r.onset < 0 && std::abs(q - from) > deg2rad(0.1)) r.onset = world->time();
  }
  r.final_position = world->joint_position(role);
  const double tick_size = model.tick_angle * model.joint_rate_of_shaft(model.shaft_of_joint(tick_q));
  for (const auto& [t, q] : trace)
    if (r.onset >= 0 && t >= r.onset && std::abs(q - tick_q) <= tick_size) {
      r.arrival = t;
      break;
    }
  return r;
}

TEST(ServoModel, TicksFollowTableOneResolutionsAndTheLinkageIsNonLinear) {
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  SimActuators& servos = *drives;
  const struct {
    JointName joint;
    double resolution_deg;
  } table1[] = {{"left_eye_pan", 0.37},   {"left_eye_tilt", 0.28}, {"right_eye_pan", 0.33},
                {"right_eye_tilt", 0.27}, {"neck_pan", 0.71},      {"neck_tilt", 0.17}};
  for (const auto& row : table1) {
    const ServoModel& m = servos.servo(row.joint);
    SCOPED_TRACE(row.joint);
    const double range = m.joint_of_tick(m.max_tick()) - m.joint_of_tick(m.min_tick());
    const double average = range / (m.max_tick() - m.min_tick());
    EXPECT_NEAR(rad2deg(average), row.resolution_deg, 0.01);
    EXPECT_GE(m.min_tick(), 0);
    EXPECT_LE(m.max_tick(), 254);  // a Mini SSC data byte is never 0xFF
    // Four-bar linkage: ticks are finer near the centre than at the ends.
    const double centre_step = m.joint_of_tick(m.neutral_tick + 1) - m.joint_of_tick(m.neutral_tick);
    const double end_step = m.joint_of_tick(m.max_tick()) - m.joint_of_tick(m.max_tick() - 1);
    EXPECT_GT(end_step, 1.05 * centre_step);
    // Quantisation: a command maps to the nearest tick, and ticks round-trip.
    for (int tick = m.min_tick(); tick <= m.max_tick(); ++tick) ASSERT_EQ(m.tick_of_joint(m.joint_of_tick(tick)), tick);
    const double between = 0.5 * (m.joint_of_tick(m.neutral_tick + 3) + m.joint_of_tick(m.neutral_tick + 4));
    EXPECT_EQ(m.tick_of_joint(between - 1e-6), m.neutral_tick + 3);
    EXPECT_EQ(m.tick_of_joint(between + 1e-6), m.neutral_tick + 4);
    EXPECT_EQ(m.tick_of_joint(10.0), m.max_tick());
    EXPECT_EQ(m.tick_of_joint(-10.0), m.min_tick());
  }
}

TEST(SimActuators, StepsReachTheirTargetWithinOneTick) {
  for (JointName role : {"left_eye_pan", "left_eye_tilt", "right_eye_pan", "neck_pan", "neck_tilt", "jaw"}) {
    for (double deg : {5.0, 12.3, -17.0}) {
      double target = deg2rad(deg);
      if (role == "jaw") target = deg2rad(std::abs(deg));
      SCOPED_TRACE(role + " to " + std::to_string(rad2deg(target)) + " deg");
      auto world = test::empty_world();
      auto drives = test::drives(*world);
      SimActuators& servos = *drives;
      const ServoModel& m = servos.servo(role);
      const int tick = m.tick_of_joint(target);
      const double tick_size = std::abs(m.joint_of_tick(tick + 1) - m.joint_of_tick(tick));
      const StepResponse r = step(role, 0.0, target, 1.5);
      EXPECT_NEAR(r.final_position, target, tick_size);
      // It settles on the commanded tick itself; gravity on the neck may sag it by less than half a tick.
      EXPECT_NEAR(r.final_position, m.joint_of_tick(tick), 0.5 * tick_size);
    }
  }
}

TEST(SimActuators, SlewLimitBoundsTheSpeedAndTheTimeOfLargeSteps) {
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  SimActuators& servos = *drives;
  for (JointName role : {"left_eye_pan", "neck_pan"}) {
    SCOPED_TRACE(role);
    const ServoModel& m = servos.servo(role);
    const double amplitude = deg2rad(30.0);
    const StepResponse r = step(role, -0.5 * amplitude, 0.5 * amplitude, 1.5);
    // The linkage scales shaft speed into joint speed by at most (1 + 2c) at the ends of the range.
    const double max_joint_speed = m.max_speed * (1.0 + 2.0 * m.linkage);
    EXPECT_LE(r.peak_speed, 1.05 * max_joint_speed);
    EXPECT_GE(r.peak_speed, 0.8 * m.max_speed * (1.0 - m.linkage));  // it does reach its slew rate
    ASSERT_GT(r.arrival, 0.0);
    EXPECT_GE(r.arrival - r.onset, 0.9 * amplitude / max_joint_speed);
  }
}

TEST(SimActuators, EyeSaccadesAreFastAndTheNeckIsSlower) {
  // Fig. 2: a 20 deg horizontal eye movement takes about 60-80 ms, near human saccade durations.
  const StepResponse eye = step("left_eye_pan", deg2rad(-10), deg2rad(10));
  const double eye_ms = 1000.0 * (eye.arrival - eye.onset);
  EXPECT_GE(eye_ms, 55.0);
  EXPECT_LE(eye_ms, 85.0);
  const StepResponse neck = step("neck_pan", deg2rad(-10), deg2rad(10));
  const double neck_ms = 1000.0 * (neck.arrival - neck.onset);
  EXPECT_GT(neck_ms, 2.0 * eye_ms);
}

TEST(SimActuators, EachServoIsUpdatedOncePerSerialCycle) {
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  SimActuators& servos = *drives;
  EXPECT_DOUBLE_EQ(servos.update_period(), 0.0225);
  // Run to the middle of a cycle, then command the last servo on the line: it must wait for its own slot.
  while (world->time() < 0.1) {
    servos.advance();
    world->step();
  }
  const JointName last = "smile";
  const int before = servos.target_tick(last);
  servos.write({{last, CommandMode::position, deg2rad(10.0)}});
  const int wanted = servos.servo(last).tick_of_joint(deg2rad(10.0));
  ASSERT_NE(before, wanted);
  double latched = -1.0;
  const double written = world->time();
  while (world->time() < 0.2) {
    servos.advance();
    if (latched < 0 && servos.target_tick(last) == wanted) latched = world->time();
    world->step();
  }
  ASSERT_GT(latched, 0.0);
  EXPECT_LE(latched - written, servos.update_period() + 0.0011);
  // Slots of servo i (of n) fall at k*period + i*period/n.
  const double slot_phase = std::fmod(latched, servos.update_period());
  EXPECT_NEAR(slot_phase, servos.update_period() * 8.0 / 9.0, 0.0011);
}

TEST(SimActuators, CapabilitiesCarryLimitsAndModes) {
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  SimActuators& servos = *drives;
  const auto caps = servos.capabilities();
  ASSERT_EQ(caps.size(), 9u);
  for (const auto& c : caps) {
    EXPECT_TRUE(c.position_mode);
    EXPECT_FALSE(c.velocity_mode);
    EXPECT_LT(c.min_position, c.max_position);
    EXPECT_GT(c.max_velocity, 0.0);
    EXPECT_GT(c.resolution, 0.0);
  }
  EXPECT_THROW(servos.write({{"neck_pan", CommandMode::velocity, 1.0}}), std::invalid_argument);
}

TEST(SimActuators, StopHoldsThePresentPosition) {
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  SimActuators& servos = *drives;
  servos.write({{"neck_pan", CommandMode::position, deg2rad(60.0)}});
  while (world->time() < 0.15) {
    servos.advance();
    world->step();
  }
  servos.stop();
  const double at_stop = world->joint_position("neck_pan");
  while (world->time() < 1.0) {
    servos.advance();
    world->step();
  }
  EXPECT_GT(at_stop, deg2rad(5.0));
  EXPECT_NEAR(world->joint_position("neck_pan"), at_stop, deg2rad(6.0));
  EXPECT_LT(world->joint_position("neck_pan"), deg2rad(40.0));
}

}  // namespace
}  // namespace gazelab
