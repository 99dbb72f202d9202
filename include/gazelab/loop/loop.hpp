#pragma once
// The loop as an object: a few set-up steps build it from a scenario and a rig (the world or the hardware, the
// trackers, the controller behind its delay line and safety layer, the recorder), then step() advances it one frame
// of the fastest camera. run_scenario drives it for run, view, test and sweep; a caller may step it itself.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/loop/runner.hpp"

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

  // Commands from outside the loop (a Python agent's action), as if the controller had made them at the last
  // frame: through the same latency line and safety layer as the controller's.
  void command(std::vector<JointCommand> commands);

  long frames_done() const;
  // What the last frame saw and did: its time, the cameras' frames (images, intrinsics, truth in simulation), the
  // trackers' targets, what the joints measured, the gyro's last sample; the log row, and the names of its extras.
  double time() const;
  const std::vector<Frame>& frames() const;
  const std::vector<Target>& targets() const;
  const std::vector<JointState>& joints() const;
  const std::optional<Eigen::Vector3d>& gyro() const;
  const LogRow& row() const;
  const std::vector<std::string>& column_names() const;
  // The drives' joints and what each takes, as the backend says.
  std::vector<JointCapabilities> capabilities() const;
  // The run's note so far ("" while running; "interrupted", "stopped: ..." or "the video ended").
  const std::string& note() const;

 private:
  struct Parts;
  std::unique_ptr<Parts> p_;
};

}  // namespace gazelab
