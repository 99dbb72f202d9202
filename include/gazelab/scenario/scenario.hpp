#pragma once
// A scenario file (YAML) read into a validated Scenario: head, stimulus, cameras, timing, tracker, controller, rig.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gazelab/core/head.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/scenario/expectations.hpp"
#include "gazelab/sim/disturbance.hpp"
#include "gazelab/sim/stimuli.hpp"

namespace gazelab {

// Where models/, scenarios/ and rigs/ live: $GAZELAB_DATA_DIR, else the source tree the program was built from.
std::filesystem::path data_dir();
// The nose tracker's BlazeFace model where scripts/setup.sh puts it: models/blazeface/ in data_dir().
std::filesystem::path blazeface_model_path();

// The working tree a file lies in: its nearest enclosing folder that holds models/heads/ (a clone of this
// repository, or any folder laid out like one); empty when there is none.
std::filesystem::path working_tree(const std::filesystem::path& file);

// The data folders a relative path named in `file` is looked up in, after the file's own folder: the working tree
// holding `file` ($GAZELAB_DATA_DIR in its place when set), then the installed data (data_dir()); no duplicates.
std::vector<std::filesystem::path> data_folders(const std::filesystem::path& file);

// A path named in `file`: as it is when absolute, else the first of beside `file` and data_folders(file) where it
// exists; when it exists nowhere, where it would be in the first data folder (for the message).
std::filesystem::path resolve_data_path(const std::filesystem::path& value, const std::filesystem::path& file);

// A path as to_yaml writes it: absolute, except while a PortablePaths lives: then relative to the working tree
// that holds both the path and that folder (so a run folder inside a clone reruns in any clone), else absolute.
std::string portable_path(const std::filesystem::path& p);

// While one lives (on this thread), to_yaml writes paths for a file in `folder` (a run folder's scenario.yaml).
class PortablePaths {
 public:
  explicit PortablePaths(const std::filesystem::path& folder);
  ~PortablePaths();
  PortablePaths(const PortablePaths&) = delete;
  PortablePaths& operator=(const PortablePaths&) = delete;

 private:
  std::filesystem::path previous_;
};

// The size and rate every camera renders at (default: the dominant camera's native ones).
struct CameraSettings {
  int width = 160;
  int height = 120;
  double fps = 30.0;                    // the loop's rate, and every camera's unless `rates` gives it a slower one
  std::map<std::string, double> rates;  // Hz, by camera name: cameras that render less often than the loop
  double rate_of(const std::string& camera) const {
    const auto it = rates.find(camera);
    return it == rates.end() ? fps : it->second;
  }
};

// Faults and settings of the head's gyro in a run (simulation only).
struct GyroSettings {
  double noise_deg_s = -1.0;                                // white noise std per axis; < 0: the head's own (head.yaml)
  double stall_at = -1.0;                                   // s, when the gyro fails; < 0: never
  enum class Stall { freeze, drop } stall = Stall::freeze;  // freeze: repeats its last reading; drop: goes silent
  double spike_at = -1.0;      // s, one sample off by spike_deg_s on every axis (a glitch on its bus); < 0: never
  double spike_deg_s = 500.0;  // how far off
  // The sensing guard's bound: a sample further from the last one it took than this angular acceleration allows
  // (over one sample period, plus the noise) is a glitch, and the one before stands in for it.
  double max_accel_deg_s2 = 20000.0;
};

// A camera or tracker fault injected into a run: freeze (the camera hands over its last frame again, time stamp
// and all), stop (it delivers nothing), nan (the tracker's estimate is not a number), for `seconds` from `at`.
struct SensingFault {
  enum class Kind { freeze, stop, nan } kind = Kind::freeze;
  std::string camera;  // a camera of the head; empty: the dominant one
  double at = 1.0;
  double seconds = 0.5;
};

// Another actuator model for every joint of the head on some axes (the identified plant replaced by VISCA cameras,
// say), with its options.
struct ActuatorOverride {
  std::vector<Axis> axes;
  ComponentChoice model;  // type: the actuator model
  bool enabled() const { return !axes.empty(); }
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  HeadSpec head;  // as head.yaml describes it, with actuator_override applied
  ActuatorOverride actuator_override;
  std::map<JointName, double> initial_pose;  // rad
  ComponentChoice stimulus;
  DistractorSpec distractor;
  DisturbanceSpec disturbance;  // a world joint moved along a set path (the torso under the head)
  GyroSettings gyro;
  std::vector<SensingFault> faults;  // injected into the cameras and the tracker
  // The loop's guard against faults in sensing: a frame no newer than the camera's last one, no frame, or an
  // estimate that is not a number is not acted on (the head holds: the safety layer stops it once commands are
  // stale), and a gyro sample past max_accel_deg_s2 is replaced by the last good one. Counted in summary.json either
  // way; false: the faults reach the trackers and the controller (to see what the guard is for).
  bool sensing_guard = true;
  CameraSettings cameras;
  double timestep = 0.001;
  LightingSpec lighting;  // the room's lights as this run has them
  double latency = 0.0;
  double duration = 10.0;
  double controller_start = 0.0;  // s: before it the trackers run but the loop is open (the head holds still)
  std::uint64_t seed = 1;
  ComponentChoice tracker;
  ComponentChoice controller;
  std::filesystem::path rig;
  bool record_video = true;
  bool record_frames = false;       // every camera's frames, lossless (PNG), with their ground truth, for replay
  std::vector<Expectation> expect;  // what the run's metrics.json must show (gazelab test)

  StimulusSpec stimulus_spec() const { return make_stimulus(stimulus, distractor); }
};

// Reads and validates a scenario. overrides are "key.path=value" (value in YAML syntax), applied before checking.
// Every problem throws ConfigError naming the file, the line and the key: among them a controller that needs a
// joint the head lacks.
Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// The resolved scenario, every default filled in, as YAML: written from the same descriptions that read it.
std::string to_yaml(const Scenario& scenario);

// A commented starting scenario for a head, to be written to `file` (`gazelab init`): every key at its default
// (a pendulum, the truth tracker, no controller), each top-level key under a comment saying what it is.
std::string starting_scenario(const std::string& head, const std::filesystem::path& file);

}  // namespace gazelab
