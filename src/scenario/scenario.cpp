#include "gazelab/scenario/scenario.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include "gazelab/core/units.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "gazelab/sim/world.hpp"
#include "registry.hpp"

namespace gazelab {
namespace {

namespace fs = std::filesystem;
using detail::ReadContext;
using detail::Schema;
using detail::YamlReader;

void apply_override(YAML::Node root, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("--set", 0, spec, "expected key.path=value");
  const std::string path = spec.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(spec.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    throw ConfigError("--set", 0, path, "malformed value: " + e.msg);
  }
  YAML::Node node;
  node.reset(root);
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ConfigError("--set", 0, path, "empty key in the path");
    if (dot == std::string::npos) {
      node[part] = value;
      return;
    }
    if (node[part] && !node[part].IsMap()) throw ConfigError("--set", 0, path, part + " is not a mapping");
    YAML::Node next = node[part];
    node.reset(next);
    start = dot + 1;
  }
}

// A key naming a registered component: read and written by its registry.
template <class R>
Schema<Scenario>::Reader component_reader(const R& registry, ComponentChoice Scenario::*member, std::string fallback) {
  return [&registry, member, fallback](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
    s.*member = registry.read(c, n, k, fallback);
  };
}
// The scenario runs on `head`, every camera at the dominant one's native size and rate until cameras: says
// otherwise; false (cameras untouched) for a head without a camera.
bool use_head(Scenario& s, HeadSpec head) {
  s.head = std::move(head);
  if (s.head.cameras.empty()) return false;
  const auto& dom = s.head.dominant();
  s.cameras = {dom.width, dom.height, dom.fps, {}};
  return true;
}

template <class R>
Schema<Scenario>::Writer component_writer(const R& registry, ComponentChoice Scenario::*member) {
  return [&registry, member](YAML::Emitter& out, const Scenario& s) { registry.write(out, s.*member); };
}

// One description of the scenario file's keys, in reading order: the head first, so that later keys are checked
// against its joints, cameras and off-screen buffer.
Schema<Scenario> scenario_schema() {
  Schema<CameraSettings> cameras;
  cameras
      .number(
          "width", [](auto& c) -> int& { return c.width; }, 1.0)
      .doc("px", "every camera's rendered width (default: the dominant camera's native one)")
      .number(
          "height", [](auto& c) -> int& { return c.height; }, 1.0)
      .doc("px", "every camera's rendered height (default: the dominant camera's native one)")
      .number(
          "fps", [](auto& c) -> double& { return c.fps; }, 0.0, 1000.0, true)
      .doc("Hz", "the loop's frame rate, and every camera's unless rates gives it a slower one")
      .custom(
          "rates",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, CameraSettings& s) {
            if (!n.IsMap()) c.r.fail(n, k, "expected a mapping of camera: Hz");
            for (auto it = n.begin(); it != n.end(); ++it) {
              const std::string name = c.r.key(it->first, k);
              if (!c.head.camera(name))
                c.r.fail(it->first, k + "." + name, "head " + c.head.name + " has no camera " + name);
              // The loop runs at the fastest camera: fps, read before this key.
              s.rates[name] = c.r.checked(it->second, k + "." + name, 0.0, s.fps, true);
            }
          },
          [](YAML::Emitter& out, const CameraSettings& s) {
            out << YAML::Flow << YAML::BeginMap;
            for (const auto& [name, hz] : s.rates) out << YAML::Key << name << YAML::Value << hz;
            out << YAML::EndMap;
          })
      .type("mapping of camera: Hz")
      .doc("Hz", "cameras that render less often than the loop, by name (each at most fps)");
  Schema<DistractorSpec> distractor;
  distractor.flag("enabled", [](auto& d) -> bool& { return d.enabled; })
      .doc("", "a skin-coloured ellipsoid crossing the view; naming a distractor switches it on unless this is false")
      .number(
          "distance", [](auto& d) -> double& { return d.distance; }, 0.2, 3.0)
      .doc("m", "its plane's distance along the dominant camera's optical axis (at the initial pose)")
      .number(
          "start", [](auto& d) -> double& { return d.start; }, 0.0)
      .doc("s", "when it sets off")
      .number(
          "speed", [](auto& d) -> double& { return d.speed; }, 0.0)
      .doc("m/s", "its speed along u, in its plane")
      .number("from_u", [](auto& d) -> double& { return d.from_u; })
      .doc("m", "where it starts, along the camera's image right in its plane (0: on the optical axis)")
      .number("to_u", [](auto& d) -> double& { return d.to_u; })
      .doc("m", "where it stops, the same way")
      .number("v", [](auto& d) -> double& { return d.v; })
      .doc("m", "its height in its plane, along the camera's image up");
  Schema<DisturbanceSine> sine;
  sine.degrees("amplitude_deg", [](auto& d) -> double& { return d.amplitude; })
      .doc("", "the sine's amplitude")
      .number(
          "freq_hz", [](auto& d) -> double& { return d.frequency; }, 0.0, 50.0, true)
      .doc("Hz", "its frequency")
      .number(
          "start", [](auto& d) -> double& { return d.start; }, 0.0)
      .doc("s", "when it starts")
      .number(
          "stop", [](auto& d) -> double& { return d.stop; }, 0.0)
      .doc("s", "when it stops");
  Schema<DisturbanceStep> step;
  step.number(
          "t", [](auto& d) -> double& { return d.t; }, 0.0)
      .doc("s", "when the move starts")
      .degrees("deg", [](auto& d) -> double& { return d.angle; })
      .doc("", "where it ends");
  Schema<DisturbanceSpec> disturbance;
  disturbance
      .custom(
          "joint",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, DisturbanceSpec& d) {
            d.joint = c.r.scalar<std::string>(n, k, "a joint name");
            // A joint of the world that the head does not drive: in the MJCF, but not one of head.yaml's joints.
            if (c.head.joint(d.joint))
              c.r.fail(n, k,
                       "joint " + d.joint + " is driven by head " + c.head.name + "; a disturbance moves another");
            if (!World::describe_head(c.head.mjcf).ranges.count(d.joint))
              c.r.fail(n, k, "the MJCF " + c.head.mjcf.string() + " has no limited hinge named '" + d.joint + "'");
          },
          [](YAML::Emitter& out, const DisturbanceSpec& d) { out << d.joint; })
      .type("a world joint of the MJCF")
      .doc("", "the joint it moves: one the head does not drive (the Babybot's torso under its head)")
      .list("sines", [](auto& d) -> std::vector<DisturbanceSine>& { return d.sines; }, sine,
            {"amplitude_deg", "freq_hz"})
      .doc("", "sines added to the joint's path")
      .list("steps", [](auto& d) -> std::vector<DisturbanceStep>& { return d.steps; }, step, {"t", "deg"})
      .doc("", "steps of the joint, each a minimum-jerk move")
      .number(
          "step_time", [](auto& d) -> double& { return d.step_time; }, 0.0, 60.0, true)
      .doc("s", "each step's move time (a real torso motor cannot jump)");
  Schema<GyroSettings> gyro;
  gyro.number(
          "noise_deg_s", [](auto& g) -> double& { return g.noise_deg_s; }, -1.0, 1000.0)
      .doc("deg/s", "white noise per axis (standard deviation); < 0: the head's own (head.yaml)")
      .number(
          "stall_at", [](auto& g) -> double& { return g.stall_at; }, -1.0)
      .doc("s", "when the gyro fails; < 0: never")
      .choice(
          "stall", [](auto& g) -> GyroSettings::Stall& { return g.stall; },
          std::vector<std::pair<std::string, GyroSettings::Stall>>{{"freeze", GyroSettings::Stall::freeze},
                                                                   {"drop", GyroSettings::Stall::drop}})
      .doc("", "how it fails: freeze repeats its last reading, drop goes silent")
      .number(
          "spike_at", [](auto& g) -> double& { return g.spike_at; }, -1.0)
      .doc("s", "when one sample is off by spike_deg_s on every axis (a glitch on its bus); < 0: never")
      .number(
          "spike_deg_s", [](auto& g) -> double& { return g.spike_deg_s; }, -1e5, 1e5)
      .doc("deg/s", "how far off that sample is")
      .number(
          "max_accel_deg_s2", [](auto& g) -> double& { return g.max_accel_deg_s2; }, 0.0, 1e7, true)
      .doc("deg/s^2",
           "the sensing guard's bound: a sample further from the last good one than this allows is a glitch");
  Schema<SensingFault> fault;
  fault
      .choice(
          "fault", [](auto& f) -> SensingFault::Kind& { return f.kind; },
          std::vector<std::pair<std::string, SensingFault::Kind>>{{"freeze", SensingFault::Kind::freeze},
                                                                  {"stop", SensingFault::Kind::stop},
                                                                  {"nan", SensingFault::Kind::nan}})
      .doc("",
           "freeze: the camera hands over its last frame again; stop: it delivers nothing; nan: the estimate is NaN")
      .custom(
          "camera",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, SensingFault& f) {
            f.camera = c.r.scalar<std::string>(n, k, "a camera name");
            std::string names;
            for (const auto& cam : c.head.cameras) {
              if (cam.name == f.camera) return;
              names += (names.empty() ? "" : ", ") + cam.name;
            }
            c.r.fail(n, k, "head " + c.head.name + " has no camera '" + f.camera + "' (cameras: " + names + ")");
          },
          [](YAML::Emitter& out, const SensingFault& f) { out << f.camera; })
      .type("a camera of the head")
      .doc("", "the camera it hits (default: the dominant one)")
      .number(
          "at", [](auto& f) -> double& { return f.at; }, 0.0)
      .doc("s", "when it starts")
      .number(
          "seconds", [](auto& f) -> double& { return f.seconds; }, 0.0, 1e6, true)
      .doc("s", "how long it lasts");
  Schema<Scenario> physics;
  physics
      .number(
          "timestep", [](auto& s) -> double& { return s.timestep; }, 0.0, 0.01, true)
      .doc("s", "MuJoCo's physics step");
  Schema<LightingSpec> lighting;
  lighting
      .number(
          "intensity", [](auto& l) -> double& { return l.intensity; }, 0.0, 10.0)
      .doc("", "every light of the room and the headlight scaled by this (1: as models/scenes/room.xml has them)")
      .custom(
          "colour",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, LightingSpec& l) {
            if (!n.IsSequence() || n.size() != 3) c.r.fail(n, k, "expected [r, g, b], each 0..2");
            for (int i = 0; i < 3; ++i) l.colour[i] = c.r.checked(n[i], k, 0.0, 2.0);
          },
          [](YAML::Emitter& out, const LightingSpec& l) {
            out << YAML::Flow << YAML::BeginSeq << l.colour[0] << l.colour[1] << l.colour[2] << YAML::EndSeq;
          })
      .type("[r, g, b], each 0..2")
      .doc("", "a tint: each light's red, green and blue scaled by these (a cool light: [0.8, 0.95, 1.2])")
      .custom(
          "direction",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, LightingSpec& l) {
            if (n.IsSequence() && n.size() == 0) {
              l.direction.reset();
              return;
            }
            if (!n.IsSequence() || n.size() != 3) c.r.fail(n, k, "expected [x, y, z] or [] (the room's own)");
            Eigen::Vector3d d;
            for (int i = 0; i < 3; ++i) d[i] = c.r.checked(n[i], k, -1e6, 1e6);
            if (d.norm() < 1e-9) c.r.fail(n, k, "a direction needs a length");
            l.direction = d;
          },
          [](YAML::Emitter& out, const LightingSpec& l) {
            out << YAML::Flow << YAML::BeginSeq;
            if (l.direction) out << (*l.direction)[0] << (*l.direction)[1] << (*l.direction)[2];
            out << YAML::EndSeq;
          })
      .type("[x, y, z] or []")
      .doc("", "where the key light (the room's brightest directional light) shines to, world frame; []: the room's");
  Schema<Scenario> record;
  record.flag("video", [](auto& s) -> bool& { return s.record_video; })
      .doc("", "write video.avi: the cameras side by side with the image centre, truth and estimate marked")
      .flag("frames", [](auto& s) -> bool& { return s.record_frames; })
      .doc("",
           "write each camera's frames as PNG with their intrinsics and truth (frames/; gazelab replay reads them)");

  Schema<Scenario> s;
  s.text("name", [](auto& s) -> std::string& { return s.name; })
      .doc("", "the run's name (default: the file's name); run folders are named after it")
      .custom(
          "head",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            const auto value = c.r.scalar<std::string>(n, k, "a head name or folder");
            const fs::path description = head_description(value, c.r.file());
            if (!detail::is_file(description)) c.r.fail(n, k, "head model not found: " + description.string());
            if (!use_head(s, load_head(value, c.r.file())))
              c.r.fail(n, k, "head " + s.head.name + " has no camera to run a scenario on");
          },
          [](YAML::Emitter& out, const Scenario& s) { out << portable_path(s.head.description); })
      .type("a head name or folder")
      .doc("", "the head to run on: a name under models/heads/ (gazelab list heads), a head folder or its head.yaml")
      .custom(
          "actuator_override",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            if (n.IsMap() && n.size() == 0) return;  // none (as a run folder's scenario.yaml writes it)
            if (!n.IsMap() || !n["axes"] || !n["model"])
              c.r.fail(n, k, "expected {axes: [pan, tilt, ...], model: NAME, options...}");
            if (!n["axes"].IsSequence() || n["axes"].size() == 0)
              c.r.fail(n["axes"], k + ".axes", "expected a list of axes (pan, tilt, zoom, roll)");
            ActuatorOverride o;
            for (const auto& a : n["axes"]) {
              const auto name = c.r.scalar<std::string>(a, k + ".axes", "an axis");
              bool known = false;
              for (Axis axis : {Axis::pan, Axis::tilt, Axis::zoom, Axis::roll})
                if (name == axis_name(axis)) {
                  o.axes.push_back(axis);
                  known = true;
                }
              if (!known) c.r.fail(a, k + ".axes", "unknown axis '" + name + "' (pan, tilt, zoom, roll)");
            }
            const auto model = c.r.scalar<std::string>(n["model"], k + ".model", "an actuator model");
            const auto* entry = detail::actuator_models().find(model);
            if (!entry)
              c.r.fail(n["model"], k + ".model",
                       "unknown actuator model '" + model + "' (known: " + detail::actuator_models().list() + ")");
            o.model = {model, entry->defaults(), YamlReader::line(n["model"])};
            entry->read(c, n, k, o.model.options, {"axes", "model"});
            int replaced = 0;
            for (auto& j : s.head.joints) {
              if (j.part == Part::other || std::find(o.axes.begin(), o.axes.end(), j.axis) == o.axes.end()) continue;
              JointCapabilities caps;
              try {
                caps = entry->make(o.model.options, DriveContext{.joint = j.name, .lower = j.lower, .upper = j.upper})
                           ->capabilities();
              } catch (const std::invalid_argument& e) {
                c.r.fail(n, k, e.what());
              }
              j.actuator = model;
              j.actuator_options = o.model.options;
              j.resolution = caps.resolution;
              j.commands.clear();
              for (CommandMode m : {CommandMode::position, CommandMode::velocity, CommandMode::position_speed})
                if (caps.accepts(m)) j.commands.push_back(m);
              ++replaced;
            }
            if (replaced == 0) c.r.fail(n["axes"], k + ".axes", "head " + s.head.name + " has no joint on these axes");
            s.actuator_override = std::move(o);
          },
          [](YAML::Emitter& out, const Scenario& s) {
            const auto& o = s.actuator_override;
            out << YAML::BeginMap;
            if (o.enabled()) {
              out << YAML::Key << "axes" << YAML::Value << YAML::Flow << YAML::BeginSeq;
              for (Axis a : o.axes) out << axis_name(a);
              out << YAML::EndSeq << YAML::Key << "model" << YAML::Value << o.model.type;
              detail::actuator_models().at(o.model.type).write_keys(out, o.model.options);
            }
            out << YAML::EndMap;
          })
      .type("{axes: [pan, tilt, ...], model: NAME, options...}")
      .doc(
          "",
          "another actuator model for every joint of the head on these axes, with its options (gazelab list actuators)")
      .custom(
          "initial_pose",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            if (!n.IsMap()) c.r.fail(n, k, "expected a mapping of joint: degrees");
            for (auto it = n.begin(); it != n.end(); ++it) {
              const std::string name = c.r.key(it->first, k);
              const std::string key = k + "." + name;
              const JointSpec* j = s.head.joint(name);
              if (!j)
                c.r.fail(it->first, key,
                         "head " + s.head.name + " has no joint '" + name + "' (" + s.head.joint_choices() + ")");
              const double q = deg2rad(c.r.scalar<double>(it->second, key, "degrees"));
              if (q < j->lower - 1e-9 || q > j->upper + 1e-9) c.r.fail(it->second, key, "outside the joint's range");
              s.initial_pose[name] = q;
            }
          },
          [](YAML::Emitter& out, const Scenario& s) {
            out << YAML::BeginMap;
            for (const auto& [joint, q] : s.initial_pose) out << YAML::Key << joint << YAML::Value << rad2deg(q);
            out << YAML::EndMap;
          })
      .type("mapping of joint: deg")
      .doc("deg", "where joints start, by name (others at the head's rest pose)")
      .custom("stimulus", component_reader(detail::stimuli(), &Scenario::stimulus, "pendulum"),
              component_writer(detail::stimuli(), &Scenario::stimulus))
      .type("a stimulus: NAME or {type: NAME, options...}")
      .doc("", "what the head looks at (each stimulus and its options: gazelab schema, gazelab list stimuli)")
      .custom(
          "distractor",
          [distractor](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            s.distractor.enabled = true;  // naming one switches it on, unless it says enabled: false
            distractor.read(c, n, k, s.distractor);
          },
          [distractor](YAML::Emitter& out, const Scenario& s) { distractor.write(out, s.distractor); })
      .with_keys([](auto& s) -> DistractorSpec& { return s.distractor; }, distractor)
      .doc("", "a skin-coloured distractor crossing the view")
      .custom(
          "disturbance",
          [disturbance](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            disturbance.read(c, n, k, s.disturbance);
            if (n.size() > 0 && !s.disturbance.enabled()) c.r.fail(n, k, "needs joint: the world joint it moves");
          },
          [disturbance](YAML::Emitter& out, const Scenario& s) {
            if (s.disturbance.enabled())
              disturbance.write(out, s.disturbance);
            else
              out << YAML::Flow << YAML::BeginMap << YAML::EndMap;  // none
          })
      .with_keys([](auto& s) -> DisturbanceSpec& { return s.disturbance; }, disturbance)
      .doc("", "a world joint moved along a set path (the torso under the head); {}: none")
      .custom(
          "gyro",
          [gyro](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            gyro.read(c, n, k, s.gyro);
            if (!s.head.sensor("gyro") && (s.gyro.stall_at >= 0 || s.gyro.noise_deg_s >= 0 || s.gyro.spike_at >= 0))
              c.r.fail(n, k, "head " + s.head.name + " has no gyro (head.yaml: sensors)");
          },
          [gyro](YAML::Emitter& out, const Scenario& s) { gyro.write(out, s.gyro); })
      .with_keys([](auto& s) -> GyroSettings& { return s.gyro; }, gyro)
      .doc("", "the head's gyro in this run: noise and injected faults (simulation only)")
      .list("faults", [](auto& s) -> std::vector<SensingFault>& { return s.faults; }, fault, {"fault", "at"})
      .doc("", "faults injected into the cameras and the tracker")
      .flag("sensing_guard", [](auto& s) -> bool& { return s.sensing_guard; })
      .doc("", "do not act on a stale or missing frame, a NaN estimate or a gyro glitch (false: let faults through)")
      .nested(
          "cameras", [](auto& s) -> CameraSettings& { return s.cameras; }, cameras)
      .doc("", "the size and rate every camera renders at")
      .nested(
          "physics", [](auto& s) -> Scenario& { return s; }, physics)
      .doc("", "the simulator's settings")
      .nested(
          "lighting", [](auto& s) -> LightingSpec& { return s.lighting; }, lighting)
      .doc("", "the room's lights in this run: brighter or dimmer, tinted, the key light turned (simulation only)")
      .number(
          "latency", [](auto& s) -> double& { return s.latency; }, 0.0, 1.0)
      .doc("s", "processing delay from a frame to the command it causes (a delay line)")
      .number(
          "duration", [](auto& s) -> double& { return s.duration; }, 0.0, 3600.0, true)
      .doc("s", "simulated time the run lasts")
      .number(
          "controller_start", [](auto& s) -> double& { return s.controller_start; }, 0.0)
      .doc("s", "before it the tracker runs but the loop is open (the head holds still)")
      .custom(
          "seed",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            s.seed = c.r.scalar<std::uint64_t>(n, k, "a non-negative integer");
          },
          [](YAML::Emitter& out, const Scenario& s) { out << s.seed; })
      .type("whole number >= 0")
      .doc("",
           "seeds everything random, each from its own stream: stimulus paths, truth noise, gyro noise, line faults")
      .custom("tracker", component_reader(detail::trackers(), &Scenario::tracker, "truth"),
              component_writer(detail::trackers(), &Scenario::tracker))
      .type("a tracker: NAME or {type: NAME, options...}")
      .doc("", "what finds the target in the images (each tracker and its options: gazelab list trackers)")
      .custom("controller", component_reader(detail::controllers(), &Scenario::controller, "none"),
              component_writer(detail::controllers(), &Scenario::controller))
      .type("a controller: NAME or {type: NAME, options...}")
      .doc("", "what turns targets into joint commands (each controller and its options: gazelab list controllers)")
      .custom(
          "rig",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            s.rig = resolve_data_path(c.r.scalar<std::string>(n, k, "a rig file"), c.r.file());
          },
          // A relative rig is a run folder's own copy, beside its scenario.yaml.
          [](YAML::Emitter& out, const Scenario& s) {
            out << (s.rig.is_relative() ? s.rig.string() : portable_path(s.rig));
          })
      .type("a rig file")
      .doc("", "where commands go and images come from (rigs/sim.yaml: the simulator); --rig overrides it")
      .nested(
          "record", [](auto& s) -> Scenario& { return s; }, record)
      .doc("", "what the run folder records besides log.csv")
      .custom(
          "expect",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, Scenario& s) {
            if (!n.IsSequence()) c.r.fail(n, k, "expected a list of conditions (FIGURE >= NUMBER, ...)");
            s.expect.clear();
            const auto& catalogue = FigureCatalogue::shipped();
            for (size_t i = 0; i < n.size(); ++i) {
              const std::string ik = k + "[" + std::to_string(i) + "]";
              const YAML::Node item = n[i];
              YAML::Node that = item;
              std::string why;
              if (item.IsMap()) {
                c.r.allow(item, ik, {"that", "why"});
                if (!item["that"]) c.r.fail(item, ik, "needs that: the condition");
                that.reset(item["that"]);
                why = c.r.text(item, ik, "why", "");
              }
              Expectation e;
              try {
                e = parse_expectation(c.r.scalar<std::string>(that, ik, "a condition"));
              } catch (const std::invalid_argument& err) {
                c.r.fail(that, ik, err.what());
              }
              if (!catalogue.provides(e.figure, s.head)) {
                const std::string near = catalogue.near(e.figure, s.head);
                c.r.fail(that, ik,
                         "no metric provides '" + e.figure + "' (the figures are listed in " +
                             catalogue.file().string() + (near.empty() ? "" : "; in this section: " + near) + ")");
              }
              e.why = why;
              e.line = detail::YamlReader::line(that);
              s.expect.push_back(std::move(e));
            }
          },
          [](YAML::Emitter& out, const Scenario& s) {
            out << YAML::BeginSeq;
            for (const auto& e : s.expect) {
              if (e.why.empty()) {
                out << e.text;
              } else {
                out << YAML::BeginMap << YAML::Key << "that" << YAML::Value << e.text << YAML::Key << "why"
                    << YAML::Value << e.why << YAML::EndMap;
              }
            }
            out << YAML::EndSeq;
          })
      .type("list of FIGURE OP NUMBER, or {that: ..., why: ...}")
      .doc("",
           "what the run must show, checked by gazelab test against metrics.json (figures: "
           "scripts/report/figures.yaml)");
  return s;
}

const Schema<Scenario>& schema() {
  static const Schema<Scenario> s = scenario_schema();
  return s;
}

// What a scenario file that names only its head holds: a pendulum, the truth tracker, no controller.
Scenario default_scenario() {
  Scenario s;
  s.stimulus = detail::stimuli().defaults("pendulum");
  s.tracker = detail::trackers().defaults("truth");
  s.controller = detail::controllers().defaults("none");
  return s;
}

}  // namespace

std::vector<detail::KeyDoc> detail::scenario_keys() {
  Scenario s = default_scenario();
  s.rig = "rigs/sim.yaml";
  std::vector<KeyDoc> out;
  schema().describe(s, "", out);
  return out;
}

fs::path data_dir() {
  if (const char* env = std::getenv("GAZELAB_DATA_DIR"); env && *env) return env;
  return GAZELAB_DATA_DIR;
}

fs::path blazeface_model_path() { return data_dir() / "models/blazeface/face_detection_front_128x128_barracuda.onnx"; }

fs::path working_tree(const fs::path& file) {
  std::error_code ec;
  // No file: the working folder's tree.
  fs::path dir = (file.empty() ? fs::current_path(ec) : fs::absolute(file, ec)).lexically_normal();
  if (ec) return {};
  if (!detail::is_folder(dir)) dir = dir.parent_path();
  for (; !dir.empty(); dir = dir.parent_path()) {
    if (detail::is_folder(dir / "models/heads")) return dir;
    if (dir == dir.root_path()) break;
  }
  return {};
}

std::vector<fs::path> data_folders(const fs::path& file) {
  std::vector<fs::path> out;
  auto add = [&](const fs::path& d) {
    if (d.empty()) return;
    const fs::path n = d.lexically_normal();
    for (const auto& o : out)
      if (o == n) return;
    out.push_back(n);
  };
  const char* env = std::getenv("GAZELAB_DATA_DIR");
  add(env && *env ? fs::path(env) : working_tree(file));
  add(GAZELAB_DATA_DIR);
  return out;
}

fs::path resolve_data_path(const fs::path& value, const fs::path& file) {
  if (value.is_absolute()) return value;
  std::error_code ec;
  const fs::path beside = fs::absolute(file.parent_path() / value, ec).lexically_normal();
  if (!ec && detail::exists(beside)) return beside;
  const auto folders = data_folders(file);
  for (const auto& d : folders)
    if (detail::exists(d / value)) return d / value;
  return folders.front() / value;
}

namespace {
thread_local fs::path portable_for;  // the folder PortablePaths writes for; empty: none
}  // namespace

PortablePaths::PortablePaths(const fs::path& folder) : previous_(portable_for) {
  std::error_code ec;
  portable_for = fs::absolute(folder, ec).lexically_normal();
}
PortablePaths::~PortablePaths() { portable_for = previous_; }

std::string portable_path(const fs::path& p) {
  if (p.empty()) return {};
  std::error_code ec;
  const fs::path full = fs::absolute(p, ec).lexically_normal();
  if (ec) return p.string();
  if (portable_for.empty()) return full.string();
  const fs::path tree = working_tree(full);
  // Relative only where the folder written for lies in the same tree: anywhere else the tree is not found again.
  if (tree.empty() || working_tree(portable_for) != tree) return full.string();
  return full.lexically_relative(tree).string();
}

Scenario load_scenario(const fs::path& file, const std::vector<std::string>& overrides) {
  YamlReader r(file);
  YAML::Node root = r.load();
  std::vector<std::string> set_keys;
  for (const auto& o : overrides) set_keys.push_back(o.substr(0, o.find('=')));
  r.set_overridden(set_keys);
  for (const auto& o : overrides) {
    try {
      apply_override(root, o);
    } catch (const ConfigError& e) {
      throw ConfigError(file.string(), 0, e.key(), std::string(e.what()).substr(std::string("--set: ").size()));
    }
  }
  Scenario s = default_scenario();
  s.file = file;
  s.name = file.stem().string();
  s.rig = resolve_data_path("rigs/sim.yaml", file);
  const YAML::Node head_node = root["head"] ? root["head"] : root;
  if (!root["head"]) r.fail(root, "head", "missing: the head to run on (a name under models/heads/, or a folder)");
  const ReadContext ctx{r, s.head};
  schema().read(ctx, root, "", s);

  const YAML::Node c = root["cameras"];
  const int ow = s.head.offscreen_width, oh = s.head.offscreen_height;
  if (s.cameras.width > ow || s.cameras.height > oh) {
    const YAML::Node bad = c ? (s.cameras.width > ow ? c["width"] : c["height"]) : head_node;
    r.fail(bad ? bad : head_node, s.cameras.width > ow ? "cameras.width" : "cameras.height",
           std::to_string(s.cameras.width) + "x" + std::to_string(s.cameras.height) +
               " is larger than the off-screen buffer " + std::to_string(ow) + "x" + std::to_string(oh) + " of " +
               s.head.mjcf.string() + " (<visual><global offwidth offheight>)");
  }
  for (size_t i = 1; i < s.disturbance.steps.size(); ++i)
    if (s.disturbance.steps[i].t < s.disturbance.steps[i - 1].t)
      r.fail(root["disturbance"]["steps"][i]["t"], "disturbance.steps[" + std::to_string(i) + "].t",
             "steps go in time order");
  if (s.controller_start > s.duration)
    r.fail(root["controller_start"], "controller_start", "must be at most the duration");
  // What the controller asks of the head, asked now: a head that cannot answer is refused before anything runs.
  // Its problems are named at the controller's key (`sub`) when the file sets it, else at its type.
  const YAML::Node controller = root["controller"];
  auto fail_controller = [&](const char* sub, const std::string& message) {
    const bool map = controller && controller.IsMap();
    const char* key = map && controller[sub] ? sub : map && controller["type"] ? "type" : nullptr;
    r.fail(key ? controller[key] : controller, key ? std::string("controller.") + key : "controller",
           "the " + s.controller.type + " controller " + message + " (" + s.head.description.string() + ")");
  };
  for (const JointNeed& need : controller_needs(s.controller))
    if (!s.head.find(need))
      fail_controller("type", "needs " + need.describe() + ", which head " + s.head.name + " lacks");
  const CommandMode mode = controller_mode(s.controller);
  for (const JointName& j : controller_joints(s.controller, s.head))
    if (!s.head.joint(j)->takes(mode)) {
      std::string takes;
      for (CommandMode m : s.head.joint(j)->commands) takes += (takes.empty() ? "" : ", ") + std::string(mode_name(m));
      fail_controller("mode", std::string("sends ") + mode_name(mode) + " commands; joint " + j + " of head " +
                                  s.head.name + " takes " + takes);
    }
  if (!detail::is_file(s.rig)) r.fail(root["rig"] ? root["rig"] : root, "rig", "rig file not found: " + s.rig.string());
  return s;
}

std::string starting_scenario(const std::string& head, const fs::path& file) {
  Scenario s = default_scenario();
  s.name = file.stem().string();
  if (!use_head(s, load_head(head, file)))
    throw ConfigError("--head", 0, head, "head " + s.head.name + " has no camera");
  s.rig = "rigs/sim.yaml";
  std::map<std::string, std::string> meaning;
  for (const auto& k : detail::scenario_keys())
    if (k.key.find('.') == std::string::npos && k.key.find('[') == std::string::npos)
      meaning[k.key] = k.meaning + (k.unit.empty() ? "" : " (" + k.unit + ")");
  std::string out = "# A starting scenario for head " + s.head.name +
                    ", written by `gazelab init`: every key at its default. Run it with\n#   gazelab run " +
                    file.string() +
                    "\n# Every key, with its type, default and unit: gazelab schema (docs/scenario-reference.md); "
                    "the\n# trackers, controllers and stimuli to choose from: gazelab list.\n";
  std::istringstream yaml(to_yaml(s));
  std::string line;
  while (std::getline(yaml, line)) {
    const auto colon = line.find(':');
    const std::string key = line.substr(0, colon);
    if (colon != std::string::npos && !key.empty() && key[0] != ' ' && key[0] != '-' && meaning.count(key))
      out += "\n# " + meaning[key] + "\n";
    if (key == "head") {  // as the user named it, found from wherever the file goes
      YAML::Emitter value;
      value << head;
      line = std::string("head: ") + value.c_str();
    }
    out += line + "\n";
  }
  return out;
}

std::string to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  schema().write(out, s);
  return std::string(out.c_str()) + "\n";
}

}  // namespace gazelab
