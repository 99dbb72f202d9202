#pragma once
// The loop: stimuli, physics, cameras, tracker, controller and actuators in lockstep, recorded into a run folder.

#include <filesystem>
#include <functional>

#include "gazelab/scenario/rig.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace gazelab {

struct RunOptions {
  std::filesystem::path out_dir;  // must not exist yet; written as OUT.partial and renamed when complete
  bool progress = false;          // a progress line on stderr
};

struct RunSummary {
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  long frames = 0;
  double real_time_factor = 0.0;
  long physics_steps = 0;
  std::string renderer;
};

// Runs a scenario to its end. On any error the partial folder is removed and the error rethrown.
RunSummary run_scenario(const Scenario& scenario, const Rig& rig, const RunOptions& options);

}  // namespace gazelab
