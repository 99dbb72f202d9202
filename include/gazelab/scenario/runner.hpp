#pragma once
// The loop: stimuli, physics, cameras, tracker, controller and actuators in lockstep, recorded into a run folder.

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "gazelab/report/recorder.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace gazelab {

// What the loop saw and did at one camera frame, for observers (tests, live metrics).
struct FrameRecord {
  const LogRow& row;                  // as written to log.csv (radians and pixels)
  const std::vector<JointRole>& roles;  // the order of row.command and row.position
  const std::vector<Frame>& frames;   // the eyes' images with ground truth
  const std::vector<Target>& targets;
  const std::vector<std::string>& extra_names;  // the names of row.extra
};

struct RunOptions {
  std::filesystem::path out_dir;  // must not exist yet; written as OUT.partial and renamed when complete
  bool progress = false;          // a progress line on stderr
  bool report = false;            // build metrics.json, pictures and report.html at the end
  std::function<void(const FrameRecord&)> on_frame = nullptr;  // called after each frame is recorded
};

struct RunSummary {
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  long frames = 0;
  double real_time_factor = 0.0;       // sim_seconds / wall_seconds, set-up included
  double setup_seconds = 0.0;          // model compile, GL context, stimuli: before the first frame
  double loop_real_time_factor = 0.0;  // sim_seconds over the loop's own wall time
  long physics_steps = 0;
  std::string renderer;
  std::vector<std::pair<std::string, double>> stage_seconds;  // loop wall time by stage, in loop order
};

// Runs a scenario to its end. On any error the partial folder is removed and the error rethrown.
RunSummary run_scenario(const Scenario& scenario, const Rig& rig, const RunOptions& options);

}  // namespace gazelab
