#pragma once
// Open-loop joint scripts for servo characterisation: per-joint steps and sines, ignoring the images.

#include <map>
#include <vector>

#include "gazelab/control/gaze_controller.hpp"

namespace gazelab {

struct ScriptStep {
  JointName joint;
  double t = 0.0;      // s
  double angle = 0.0;  // rad, absolute
};

struct ScriptSine {
  JointName joint;
  double amplitude = 0.0;  // rad
  double frequency = 0.0;  // Hz
  double start = 0.0;      // s
  double stop = 1e9;       // s
};

struct ScriptOptions {
  std::vector<ScriptStep> steps;
  std::vector<ScriptSine> sines;
};

class ScriptController : public GazeController {
 public:
  // initial: the joints' angles before the first step (the scenario's initial pose).
  ScriptController(std::vector<ScriptStep> steps, std::vector<ScriptSine> sines, std::map<JointName, double> initial);
  std::string name() const override { return "script"; }
  std::vector<JointName> required_joints() const override;
  std::vector<JointCommand> update(const Percept& input) override;
  // The scripted angle of one joint at time t.
  double angle(const JointName& joint, double t) const;

 private:
  std::vector<ScriptStep> steps_;
  std::vector<ScriptSine> sines_;
  std::map<JointName, double> initial_;
  std::vector<JointName> joints_;
};

}  // namespace gazelab
