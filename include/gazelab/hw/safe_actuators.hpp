#pragma once
// The safety layer always between controller and backend: clamps to the URDF's limits, limits joint speed to its
// velocity limits, ramps from the measured (or assumed) pose instead of jumping, holds and then stops when commands
// go stale, and sends a rest pose on the way out.

#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "gazelab/core/actuators.hpp"
#include "gazelab/hw/urdf_limits.hpp"

namespace gazelab {

struct SafetyOptions {
  double stale_after = 0.08;            // s without a command before the layer holds and stops the backend
  std::map<JointRole, double> rest;     // rad; joints not named rest at 0 (or the nearest limit)
};

class SafeActuators : public Actuators {
 public:
  // Refuses (std::invalid_argument) a backend that maps a role the head lacks, or misses one the controller needs,
  // or a joint the URDF has no limits for. clock: seconds (the test clock in tests, a steady clock in use).
  // initial: the assumed pose where the backend cannot measure one (one-way boards); else backend.read().
  SafeActuators(Actuators& backend, std::map<JointRole, JointLimits> limits, const std::vector<JointRole>& head_roles,
                const std::vector<JointRole>& required, std::function<double()> clock, SafetyOptions options = {},
                std::optional<std::map<JointRole, double>> initial = std::nullopt);

  std::vector<JointCapabilities> capabilities() const override;
  void write(const std::vector<JointCommand>& commands) override;  // new targets, clamped; then tick()
  std::vector<JointState> read() override { return backend_.read(); }
  void stop() override;
  // Moves every joint towards its target at no more than its velocity limit and sends the result; holds and
  // stops once commands are stale. Call it every loop iteration.
  void tick();
  void rest();  // the rest pose, clamped, sent at once
  bool stopped() const { return stopped_; }
  double sent(JointRole role) const;  // rad, the last value passed to the backend

 private:
  struct Joint {
    JointRole role;
    JointLimits limits;
    double target = 0, current = 0;
  };
  Actuators& backend_;
  std::vector<Joint> joints_;
  std::function<double()> clock_;
  SafetyOptions options_;
  double last_write_ = 0, last_tick_ = 0;
  bool stopped_ = false;
};

}  // namespace gazelab
