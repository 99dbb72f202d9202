#pragma once
// The head's hobby servos in simulation: tick-quantised position commands through a slightly non-linear linkage,
// slew- and acceleration-limited shaft motion, and one update per servo per serial-line cycle.

#include <vector>

#include "gazelab/core/actuators.hpp"
#include "gazelab/sim/world.hpp"

namespace gazelab {

// One servo and its linkage, as the head file describes it (<numeric name="servo:ROLE">).
struct ServoModel {
  int neutral_tick = 127;
  int half_ticks = 0;       // ticks either side of neutral that span the joint range
  double tick_angle = 0.0;  // servo shaft angle per tick, rad
  double joint_mid = 0.0;   // joint angle at neutral, rad
  double joint_half = 0.0;  // half the joint range, rad
  double linkage = 0.0;     // cubic share of the four-bar map
  double max_speed = 0.0;   // shaft, rad/s
  double max_accel = 0.0;   // shaft, rad/s^2

  static ServoModel from_model(const mjModel* m, JointRole role);  // throws std::invalid_argument
  int min_tick() const { return neutral_tick - half_ticks; }
  int max_tick() const { return neutral_tick + half_ticks; }
  double joint_of_shaft(double s) const;        // the linkage map
  double joint_rate_of_shaft(double s) const;   // its derivative
  double shaft_of_joint(double q) const;        // inverse, by bisection (the map is monotonic)
  double joint_of_tick(int tick) const { return joint_of_shaft((tick - neutral_tick) * tick_angle); }
  int tick_of_joint(double q) const;            // nearest tick, clamped to the range
};

class SimActuators : public Actuators {
 public:
  explicit SimActuators(World& world);

  std::vector<JointCapabilities> capabilities() const override;
  void write(const std::vector<JointCommand>& commands) override;
  std::vector<JointState> read() override;
  void stop() override;

  // Advances the servo electronics to the world's time; call before every physics step.
  void advance();

  const ServoModel& servo(JointRole role) const;
  int target_tick(JointRole role) const;  // the tick the servo is driving to
  double update_period() const { return update_period_; }

 private:
  struct Servo {
    JointRole role;
    int actuator;
    double kv_over_kp;
    ServoModel model;
    int pending_tick = -1;   // waiting for this servo's slot on the serial line
    int target_tick = 0;
    double target_shaft = 0.0;
    double shaft = 0.0;      // reference shaft angle of the servo's internal loop
    double shaft_rate = 0.0;
    double next_slot = 0.0;  // s
  };
  Servo& find(JointRole role);

  World& world_;
  std::vector<Servo> servos_;
  double update_period_ = 0.0225;
};

}  // namespace gazelab
