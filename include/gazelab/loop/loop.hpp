#pragma once
// The loop as an object: a few set-up steps build it from a scenario and a rig (the world or the hardware, the
// trackers, the controller behind its delay line and safety layer, the recorder), then step() advances it one frame
// of the fastest camera. run_scenario drives it for run, view, test and sweep; a caller may step it itself.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gazelab/scenario/runner.hpp"

namespace gazelab {

class Loop {
 public:
  // Builds every part, writing into dir (a run folder being made). Throws before anything moves when a part
  // cannot be built or the controller's needs are not met.
  Loop(const Scenario& scenario, const Rig& rig, const std::filesystem::path& dir, const RunOptions& options);
  ~Loop();
  Loop(const Loop&) = delete;
  Loop& operator=(const Loop&) = delete;

  // Whether another frame is due: within the run's duration, not interrupted, not stopped by an error.
  bool running() const;
  // One frame: physics up to it (simulation), sense, perceive, control, actuate, record, observe. An error stops
  // the loop (running() turns false; finish() sends the head to rest and the summary's note says why).
  void step();
  // The head to rest, the writers' last jobs, the learned state; what the run did. Call once, after the last step.
  RunSummary finish();

  long frames_done() const;
  // The last frame's log row, and the names of its extra values.
  const LogRow& row() const;
  const std::vector<std::string>& column_names() const;

 private:
  struct Parts;
  std::unique_ptr<Parts> p_;
};

}  // namespace gazelab
