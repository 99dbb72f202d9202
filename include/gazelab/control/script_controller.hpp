#pragma once
// Open-loop joint scripts for servo characterisation: per-joint steps and sines, ignoring the images.

#include <map>
#include <vector>

#include "gazelab/control/gaze_controller.hpp"

namespace gazelab {

struct ScriptStep {
  JointRole joint{};
  double t = 0.0;      // s
  double angle = 0.0;  // rad, absolute
};

struct ScriptSine {
  JointRole joint{};
  double amplitude = 0.0;  // rad
  double frequency = 0.0;  // Hz
  double start = 0.0;      // s
  double stop = 1e9;       // s
};

class ScriptController : public GazeController {
 public:
  // initial: the joints' angles before the first step (the scenario's initial pose).
  ScriptController(std::vector<ScriptStep> steps, std::vector<ScriptSine> sines, std::map<JointRole, double> initial);
  std::string name() const override { return "script"; }
  std::vector<JointRole> required_roles() const override;
  std::vector<JointCommand> update(const ControlInput& input) override;
  // The scripted angle of one joint at time t.
  double angle(JointRole joint, double t) const;

 private:
  std::vector<ScriptStep> steps_;
  std::vector<ScriptSine> sines_;
  std::map<JointRole, double> initial_;
  std::vector<JointRole> joints_;
};

}  // namespace gazelab
