// The shipped testbed-core scenarios do what their files say, checked against the simulator's ground truth.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gazelab/control/script_controller.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

struct Trace {
  std::vector<double> t;
  std::vector<std::vector<double>> position;  // per frame, per role
  std::vector<std::vector<double>> command;
  std::vector<std::optional<Eigen::Vector2d>> left_truth;
  std::vector<JointName> roles;
};

Trace run(const std::string& scenario, const std::vector<std::string>& sets = {}) {
  const Scenario s = load_scenario(data_dir() / "scenarios" / scenario, sets);
  const auto dir = test::scratch_dir("scenario");
  Trace trace;
  RunOptions options{.out_dir = dir / "run"};
  options.on_frame = [&](const FrameRecord& r) {
    trace.roles = r.roles;
    trace.t.push_back(r.row.t);
    trace.position.push_back(r.row.position);
    trace.command.push_back(r.row.command);
    trace.left_truth.push_back(r.row.truth[0]);
  };
  run_scenario(s, load_rig(s.rig), options);
  std::filesystem::remove_all(dir);
  return trace;
}

size_t index_of(const Trace& tr, JointName role) {
  return static_cast<size_t>(std::find(tr.roles.begin(), tr.roles.end(), role) - tr.roles.begin());
}

TEST(Uc9PendulumWatch, BallSwingsFortyPixelsAtThePendulumPeriodAndStaysInView) {
  const Trace tr = run("uc9_pendulum_watch.yaml");
  ASSERT_EQ(tr.t.size(), 300u);
  double lo = 1e9, hi = -1e9;
  std::vector<double> crossings;  // upward crossings of the image centre column
  for (size_t k = 0; k < tr.t.size(); ++k) {
    ASSERT_TRUE(tr.left_truth[k].has_value()) << "ball out of view at t = " << tr.t[k];
    const double x = tr.left_truth[k]->x() - 79.5;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    if (k > 0) {
      const double prev = tr.left_truth[k - 1]->x() - 79.5;
      if (prev < 0 && x >= 0) crossings.push_back(tr.t[k - 1] + (tr.t[k] - tr.t[k - 1]) * -prev / (x - prev));
    }
  }
  EXPECT_NEAR(hi, 40.0, 1.0);
  EXPECT_NEAR(lo, -40.0, 1.5);
  ASSERT_GE(crossings.size(), 4u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(period, 2.0 * M_PI * std::sqrt(1.0 / 9.81), 0.02 * 2.006);
  // The head holds still: at most the one servo tick (0.71 deg at most, Table 1) between its initial pose and
  // the nearest position the safety layer's first command can reach.
  for (const auto& q : tr.position)
    for (double v : q) ASSERT_LT(std::abs(v), deg2rad(0.75));
  for (size_t j = 0; j < tr.position[0].size(); ++j)
    EXPECT_NEAR(tr.position.back()[j], tr.position[30][j], deg2rad(0.05));
}

TEST(Uc9ServoSteps, EveryStepSettlesOnItsTickBeforeTheNext) {
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_servo_steps.yaml");
  const Trace tr = run("uc9_servo_steps.yaml");
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  SimActuators& servos = *drives;
  const auto& steps = s.controller.as<ScriptOptions>().steps;
  ASSERT_GE(steps.size(), 16u);
  for (size_t i = 0; i < steps.size(); ++i) {
    const auto& st = steps[i];
    double next = s.duration;
    for (size_t j = i + 1; j < steps.size(); ++j)
      if (steps[j].joint == st.joint) {
        next = steps[j].t;
        break;
      }
    // The frame just before the joint's next step.
    size_t k = 0;
    while (k + 1 < tr.t.size() && tr.t[k + 1] < next - 1e-9) ++k;
    const ServoModel& m = servos.servo(st.joint);
    const int tick = m.tick_of_joint(st.angle);
    const double tick_size = std::abs(m.joint_of_tick(std::min(tick + 1, m.max_tick())) -
                                      m.joint_of_tick(std::min(tick + 1, m.max_tick()) - 1));
    SCOPED_TRACE(st.joint + " step to " + std::to_string(rad2deg(st.angle)) + " at " + std::to_string(st.t));
    EXPECT_NEAR(tr.position[k][index_of(tr, st.joint)], st.angle, tick_size);
    EXPECT_NEAR(tr.command[k][index_of(tr, st.joint)], st.angle, 1e-12);
  }
}

}  // namespace
}  // namespace gazelab
