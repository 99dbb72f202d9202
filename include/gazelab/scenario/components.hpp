#pragma once
// Components by name: trackers, controllers, stimuli and simulated actuator models, each registered once with its
// options' description and its factory. Scenario reading, writing, run, check and replay all go through here.

#include <any>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gazelab/control/gaze_controller.hpp"
#include "gazelab/core/head.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "gazelab/sim/stimuli.hpp"
#include "gazelab/vision/tracker.hpp"

namespace gazelab {

// A component as a file names it: its registered name and its options (the registered option struct).
struct ComponentChoice {
  std::string type;
  std::any options;
  int line = 0;  // where the file names it (0: a default)
  template <class T>
  const T& as() const {
    return std::any_cast<const T&>(options);
  }
  template <class T>
  T& as() {
    return std::any_cast<T&>(options);
  }
};

enum class ComponentKind { tracker, controller, stimulus, actuator_model };

// The registered names of one kind, in registration order.
std::vector<std::string> component_names(ComponentKind kind);
// A component with its default options; throws std::invalid_argument for an unknown name.
ComponentChoice default_component(ComponentKind kind, const std::string& name);

// What a tracker is built for: which camera, in which scenario (its seed, the image size).
struct TrackerContext {
  size_t camera = 0;
  int width = 0;  // the image the camera renders
  int height = 0;
  std::uint64_t seed = 1;
  const CameraSpec* spec = nullptr;  // the head's description of the camera (its log-polar layout, ...)
};
std::unique_ptr<Tracker> make_tracker(const ComponentChoice& choice, const TrackerContext& ctx);
// Trackers that run on every camera, not only the dominant one (the two-tracker scheme).
bool tracks_every_camera(const ComponentChoice& choice);
// Trackers that read the simulator's ground truth: they cannot run on real cameras.
bool tracker_needs_truth(const ComponentChoice& choice);
// The image width a tracker measures its pixels in, for a camera image of camera_width.
int tracking_width(const ComponentChoice& choice, int camera_width);

struct ControllerContext {
  const HeadSpec& head;
  std::vector<JointCapabilities> caps;  // of the actuators behind the safety layer
  std::map<JointName, double> initial;  // rad, the pose the loop starts from
  std::vector<Intrinsics> cameras;      // as rendered, in the head's camera order
  const ComponentChoice* tracker = nullptr;
  std::vector<JointName> needed = {};  // the controller's needs, resolved on the head, in their order
  double latency = 0.0;                // s, the scenario's processing latency (the loop's dead time)
  double frame_period = 0.0;           // s, between the dominant camera's frames (how often the law acts)
  bool between_frames = false;         // the loop calls between_frames() on every physics step (simulated drives)
};
// Resolves the controller's needs into ctx.needed and builds it; throws std::invalid_argument for one unmet.
std::unique_ptr<GazeController> make_controller(const ComponentChoice& choice, const ControllerContext& ctx);
// The joints a controller asks for, by part and axis; `check` refuses a head that cannot answer one.
std::vector<JointNeed> controller_needs(const ComponentChoice& choice);
// Whether a controller wants the binocular disparity (vergence) computed each frame.
bool controller_wants_disparity(const ComponentChoice& choice);
// The mode of the commands a controller sends.
CommandMode controller_mode(const ComponentChoice& choice);
// What `check` prints about a controller on a head at a latency and frame period (a stability interval, a warning).
std::vector<std::string> controller_notes(const ComponentChoice& choice, const HeadSpec& head, double latency,
                                          double frame_period);
// The joints a controller will command on a head: those its needs resolve to and those it names.
std::vector<JointName> controller_joints(const ComponentChoice& choice, const HeadSpec& head);

StimulusSpec make_stimulus(const ComponentChoice& stimulus, const DistractorSpec& distractor);

// Every registered component by kind: name, what it is, and its options with their defaults (YAML), for
// `gazelab list`. Backends and camera sources are listed too.
// The registered components of one kind (one of component_kinds()), or of every kind when `kind` is empty: each
// name, its summary and its options with their defaults.
std::string describe_components(const std::string& kind = {});
const std::vector<std::string>& component_kinds();  // trackers, controllers, stimuli, actuators, backends, cameras

// One drive per joint of the head, each built by its actuator model.
std::vector<std::unique_ptr<JointDrive>> make_drives(const HeadSpec& head, const World& world);

}  // namespace gazelab
