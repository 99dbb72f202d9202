#pragma once
// A scenario file (YAML) read into a validated Scenario: head, stimulus, cameras, timing, tracker, controller, rig.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/control/partitioned_controller.hpp"
#include "gazelab/control/script_controller.hpp"
#include "gazelab/sim/stimuli.hpp"
#include "gazelab/vision/democratic_tracker.hpp"
#include "gazelab/vision/truth_tracker.hpp"

namespace gazelab {

// Where models/, scenarios/ and rigs/ live: $GAZELAB_DATA_DIR, else the source tree the program was built from.
std::filesystem::path data_dir();

struct CameraSpec {
  int width = 160;
  int height = 120;
  double fps = 30.0;
};

struct TrackerSpec {
  std::string type = "truth";  // truth | democratic
  TruthTrackerOptions truth;
  DemocraticOptions democratic;
  std::string target = "ball";  // democratic presets: ball | face (blur sizes, colour prior)
  bool both_eyes = false;       // a tracker per eye (the right one shares the left one's models)
  std::vector<std::string> disabled_cues;
};

struct ControllerSpec {
  std::string type = "none";  // none | script | partitioned
  std::vector<ScriptStep> steps;
  std::vector<ScriptSine> sines;
  PartitionedOptions partitioned;
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string head = "uc9";
  std::filesystem::path head_file;
  std::map<JointRole, double> initial_pose;  // rad
  StimulusSpec stimulus;
  CameraSpec cameras;
  double timestep = 0.001;
  double latency = 0.0;
  double duration = 10.0;
  double controller_start = 0.0;  // s: before it the trackers run but the loop is open (the head holds still)
  std::uint64_t seed = 1;
  TrackerSpec tracker;
  ControllerSpec controller;
  std::filesystem::path rig;
  bool record_video = true;
  bool record_frames = false;  // the left eye's frames, lossless (PNG), with their ground truth, for replay
};

// Reads and validates a scenario. overrides are "key.path=value" (value in YAML syntax), applied before checking.
// Every problem throws ConfigError naming the file, the line and the key.
Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// The resolved scenario, every default filled in, as YAML.
std::string to_yaml(const Scenario& scenario);

}  // namespace gazelab
