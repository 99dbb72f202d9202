#pragma once
// The loop's parts, private to src/loop: what its stages share (LoopParts), the one interface behind which
// simulation and hardware differ (Io, chosen once from the rig), the trackers' stage (Perception) and the stage
// timer.

#include <Eigen/Dense>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gazelab/control/gaze_controller.hpp"
#include "gazelab/core/delay_line.hpp"
#include "gazelab/hw/safe_actuators.hpp"
#include "gazelab/loop/columns.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/scenario/connection.hpp"
#include "gazelab/vision/gabor_vergence.hpp"
#include "gazelab/vision/tracker.hpp"
#include "sensing_guard.hpp"

namespace gazelab::detail {

// Wall time per stage of the loop, so a slow run says where its time went: each stage's total, and its 95th
// percentile over the frames (a real rig keeps its frame rate only if its slow frames fit too).
class StageClock {
 public:
  void start() { last_ = std::chrono::steady_clock::now(); }
  void lap(const char* stage);
  const std::vector<std::pair<std::string, double>>& totals() const { return totals_; }
  std::vector<std::pair<std::string, double>> p95() const;

 private:
  std::chrono::steady_clock::time_point last_;
  std::vector<std::pair<std::string, double>> totals_;
  std::vector<std::vector<float>> laps_;  // each stage's laps, in totals_' order
};

// What the loop sees in one frame: a tracker for the dominant camera, one for every other camera in the
// two-tracker scheme (each following the dominant one's models), and the binocular disparity.
class Perception {
 public:
  Perception(const Scenario& s, size_t cameras, int width, int height);
  // The tracker's diagnostics and the disparity, as log columns.
  void add_columns(Columns& columns) const;
  const Tracker& dominant() const { return *trackers_[dominant_]; }
  // Whether anything here looks at camera c's images: its tracker, or the disparity.
  bool reads_image(size_t c) const;
  size_t dominant_index() const { return dominant_; }
  // fresh: which cameras delivered a new image this frame; the others keep their last target.
  void see(const std::vector<Frame>& images, const std::vector<bool>& fresh, StageClock& clock);
  // Whether the head is still, for trackers whose motion cues assume it.
  void head_still(bool still);
  std::vector<Target>& targets() { return targets_; }
  const std::vector<Target>& targets() const { return targets_; }
  const std::optional<Eigen::Vector2d>& disparity() const { return disparity_; }
  // Each camera's estimate, for the log row.
  void estimates(LogRow& row) const;

 private:
  size_t dominant_;
  std::optional<size_t> second_;
  std::vector<std::unique_ptr<Tracker>> trackers_;
  std::optional<GaborVergence> vergence_;
  std::vector<Target> targets_;
  std::optional<Eigen::Vector2d> disparity_;
};

// What the stages share, built once by the loop's set-up.
struct LoopParts {
  LoopParts(const Scenario& scenario, const Rig& rig, const std::filesystem::path& dir, const RunOptions& options)
      : s(scenario), rig(rig), dir(dir), options(options), guard(scenario) {}
  const Scenario& s;
  const Rig& rig;
  const std::filesystem::path dir;
  const RunOptions& options;
  SerialConnection connection;  // a serial board's (none on the simulated drives)
  Actuators* backend = nullptr;
  double tick_period = 0.0;
  std::vector<JointName> joints;          // the head's joints the backend drives, in the head's order
  std::map<JointName, double> assumed;    // the pose it starts from
  std::map<JointName, double> commanded;  // what the controller last commanded (the pose it starts from)
  std::vector<Intrinsics> intrinsics;     // each camera's, as its last frame gave them
  std::unique_ptr<GazeController> controller;
  std::unique_ptr<SafeActuators> actuators;
  DelayLine<std::vector<JointCommand>> delay;  // commands reach the actuators one latency after their frame
  SensingGuard guard;
  // Every command due by t to the safety layer.
  void deliver(double t);
};

// Where simulation and hardware differ: the clock, the cameras, the joints' readings, when commands are due and
// what the log says was commanded. The loop picks one from the rig and never asks which it has.
class Io {
 public:
  virtual ~Io() = default;
  virtual double now() const = 0;
  // What the loop starts from, before the backend exists: each joint's position, each camera's intrinsics, the
  // simulated drives (null on hardware), what an emulated board runs on.
  virtual double initial_position(const JointName& joint) const = 0;
  virtual Intrinsics initial_intrinsics(size_t camera) const = 0;
  virtual Actuators* simulated_drives() = 0;
  virtual double drives_update_period() const = 0;
  virtual std::atomic<double>* board_clock() = 0;
  // Whether the drives take renewals of a frame's commands between frames.
  virtual bool renewals() const = 0;
  // Called once the parts are built: the simulated side keeps them to drive between frames, and adds its columns
  // (the truth's) in their places among the others: after perception's, after the safety layer's.
  virtual void attach(LoopParts& parts, const Perception& perception) = 0;
  virtual void add_perceived_columns(Columns& columns) = 0;
  virtual void add_sensed_columns(Columns& columns) = 0;
  // Whether frame k is due (lockstep: within the duration; on the wall clock: the duration not yet past).
  virtual bool more(long k) const = 0;
  // Up to frame k: in lockstep the physics, with commands delivered on the way (true); on hardware nothing (false).
  virtual bool advance(long k) = 0;
  // Frame k's images; fresh: which cameras delivered one. False: the source has ended.
  virtual bool sense(long k, std::vector<Frame>& images, std::vector<bool>& fresh) = 0;
  // Per camera, whether its image was made (simulation renders only those something reads).
  virtual const std::vector<bool>& wanted() const = 0;
  // What the joints measure before the trackers run (placing each camera: Frame::pose), and after.
  virtual std::vector<JointState> joints_before_tracking(std::vector<Frame>& images) = 0;
  virtual std::vector<JointState> joints_after_tracking(std::vector<JointState> states) = 0;
  virtual double frame_time(const std::vector<Frame>& images, size_t dominant) const = 0;
  // When a command made at t is due at the actuators, and what follows the control stage.
  virtual double due(double t) const = 0;
  virtual void after_control() = 0;
  virtual const std::optional<Eigen::Vector3d>& gyro() const = 0;
  virtual double gyro_noise() const = 0;
  // What the log says: the command (simulation: the controller's; hardware: what the safety layer sent) and where
  // the joint is.
  virtual double logged_command(const JointName& joint) const = 0;
  virtual double logged_position(const JointName& joint, const std::vector<JointState>& states) const = 0;
  virtual World* world() = 0;
  // After the rest pose: every byte on the line taken; a run the line stopped runs on to show where the head goes.
  virtual void follow_line() = 0;
  virtual std::optional<double> run_on_after_stop(bool stopped) = 0;
  virtual double sim_seconds() const = 0;
  virtual long physics_steps() const = 0;
  virtual long rendered() const = 0;
  virtual std::string renderer() const = 0;
};

std::unique_ptr<Io> make_sim_io(const Scenario& s, const Rig& rig, const RunOptions& options);
// wall_start: when the run began (its clock's zero).
std::unique_ptr<Io> make_hardware_io(const Scenario& s, const Rig& rig,
                                     std::chrono::steady_clock::time_point wall_start);

}  // namespace gazelab::detail
