#pragma once
// The safety layer always between controller and backend, for every command mode: clamps positions to the URDF's
// limits and rates to its velocity limits, ramps positions from the measured (or assumed) pose instead of jumping,
// stops velocity-driven joints at their limits, holds (position) or zeroes (velocity) joints and then stops the
// backend when commands go stale, and sends a rest pose on the way out.

#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "gazelab/core/actuators.hpp"
#include "gazelab/hw/urdf_limits.hpp"

namespace gazelab {

struct SafetyOptions {
  double stale_after = 0.08;         // s without a command before the layer holds and stops the backend
  std::map<JointName, double> rest;  // rad; joints not named rest at 0 (or the nearest limit)
};

class SafeActuators : public Actuators {
 public:
  // Refuses (std::invalid_argument) a backend that maps a joint the head lacks, or misses one the controller needs,
  // or a joint the URDF has no limits for. clock: seconds (the test clock in tests, a steady clock in use).
  // initial: the assumed pose where the backend cannot measure one (one-way boards); else backend.read().
  SafeActuators(Actuators& backend, std::map<JointName, JointLimits> limits, const std::vector<JointName>& head_joints,
                const std::vector<JointName>& required, std::function<double()> clock, SafetyOptions options = {},
                std::optional<std::map<JointName, double>> initial = std::nullopt);

  std::vector<JointCapabilities> capabilities() const override;
  // New targets or rates, clamped; then tick(). Throws std::invalid_argument for a mode the joint's backend lacks.
  void write(const std::vector<JointCommand>& commands) override;
  std::vector<JointState> read() override { return backend_.read(); }
  void stop() override;
  // Moves position-driven joints towards their targets at no more than their speed limit, keeps velocity-driven
  // ones inside their range, and sends the result; holds and stops once commands are stale. Call it every loop
  // iteration.
  void tick();
  void rest();  // the rest pose, clamped, sent at once (velocity-only joints: zero velocity)
  bool stopped() const { return stopped_; }
  double sent(const JointName& joint) const;           // rad, the last position passed (or, for velocity, the estimate)
  double sent_velocity(const JointName& joint) const;  // rad/s, the last rate passed (0 for position joints)

 private:
  struct Joint {
    JointName name;
    JointLimits limits;
    JointCapabilities caps;
    CommandMode mode = CommandMode::position;
    double target = 0, current = 0;  // rad
    double speed = 0;                // rad/s, the ramp's speed
    double rate = 0;                 // rad/s, velocity mode
    double commanded_at = 0;         // s, its last command: a rate not renewed goes stale on its own
  };
  Joint& joint(const JointName& name);
  Actuators& backend_;
  std::vector<Joint> joints_;
  std::function<double()> clock_;
  SafetyOptions options_;
  double last_write_ = 0, last_tick_ = 0;
  bool stopped_ = false;
};

}  // namespace gazelab
