#pragma once
// The loop: stimuli, physics, cameras, tracker, controller and actuators in lockstep, recorded into a run folder.

#include <atomic>
#include <filesystem>
#include <limits>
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
  const std::atomic<bool>* interrupt = nullptr;  // set (Ctrl-C): rest pose, then a complete, shorter run folder
  // Fault injection for tests: at this simulated time an emulated board's line is cut (its pty end closes).
  double unplug_at = std::numeric_limits<double>::infinity();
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
  std::string note;  // "interrupted", or "stopped: <why>" when the line to the board failed
};

// Runs a scenario to its end. A failed serial line stops the head and still leaves a complete run folder (then
// throws); an interrupt ends the run early with a rest pose. On any other error the partial folder is removed and
// the error rethrown.
RunSummary run_scenario(const Scenario& scenario, const Rig& rig, const RunOptions& options);

}  // namespace gazelab
