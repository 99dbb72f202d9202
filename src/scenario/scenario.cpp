#include "gazelab/scenario/scenario.hpp"

#include <cstdlib>
#include <set>

#include "gazelab/core/units.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/sim/world.hpp"
#include "yaml_reader.hpp"

namespace gazelab {
namespace {

namespace fs = std::filesystem;
using detail::YamlReader;

// A relative path is looked up beside the scenario file first, then in the data folder.
fs::path resolve(const fs::path& value, const fs::path& scenario_file) {
  if (value.is_absolute()) return value;
  const fs::path beside = scenario_file.parent_path() / value;
  if (fs::exists(beside)) return beside;
  return data_dir() / value;
}

void apply_override(YAML::Node root, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set", 0, spec, "expected key.path=value");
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

Eigen::Vector2d pair_of(const YamlReader& r, const YAML::Node& map, const std::string& path, const char* key,
                        const Eigen::Vector2d& fallback) {
  const YAML::Node n = map[key];
  const std::string k = YamlReader::join(path, key);
  if (!n) return fallback;
  if (!n.IsSequence() || n.size() != 2) r.fail(n, k, "expected [x, y]");
  return {r.scalar<double>(n[0], k, "a number"), r.scalar<double>(n[1], k, "a number")};
}

JointRole joint_of(const YamlReader& r, const YAML::Node& n, const std::string& key, const HeadDescription& head) {
  const auto name = r.scalar<std::string>(n, key, "a joint role");
  const auto role = parse_role(name);
  if (!role) r.fail(n, key, "unknown joint role '" + name + "'");
  if (!head.has_role(*role)) r.fail(n, key, "the head has no joint '" + name + "'");
  return *role;
}

void read_stimulus(const YamlReader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node n = root["stimulus"];
  if (!n) return;
  const std::string p = "stimulus";
  if (!n.IsMap()) r.fail(n, p, "expected a mapping");
  const std::string type = r.text(n, p, "type", "pendulum");
  auto& st = s.stimulus;
  if (type == "pendulum") {
    st.type = StimulusType::pendulum;
    r.allow(n, p, {"type", "length", "distance", "amplitude_px", "centre_px"});
    st.pendulum.length = r.number(n, p, "length", st.pendulum.length, 0.05, 5.0);
    st.pendulum.distance = r.number(n, p, "distance", st.pendulum.distance, 0.1, 3.0);
    st.pendulum.amplitude_px = r.number(n, p, "amplitude_px", st.pendulum.amplitude_px);
    st.pendulum.centre_px = pair_of(r, n, p, "centre_px", st.pendulum.centre_px);
  } else if (type == "step") {
    st.type = StimulusType::step;
    r.allow(n, p, {"type", "distance", "offset_px", "approach_px", "approach_time"});
    st.step.distance = r.number(n, p, "distance", st.step.distance, 0.1, 3.0);
    st.step.offset_px = pair_of(r, n, p, "offset_px", st.step.offset_px);
    st.step.approach_px = pair_of(r, n, p, "approach_px", st.step.approach_px);
    st.step.approach_time = r.number(n, p, "approach_time", st.step.approach_time, 0.0, 60.0);
  } else if (type == "face") {
    st.type = StimulusType::face;
    r.allow(n, p, {"type", "distance", "path"});
    st.face.distance = r.number(n, p, "distance", st.face.distance, 0.3, 3.0);
    if (const YAML::Node path = n["path"]) {
      const std::string pp = p + ".path";
      const std::string kind = r.text(path, pp, "type", "line");
      auto& f = st.face;
      if (kind == "line") {
        f.path = PathType::line;
        r.allow(path, pp, {"type", "from", "to", "period"});
        f.from = pair_of(r, path, pp, "from", f.from);
        f.to = pair_of(r, path, pp, "to", f.to);
      } else if (kind == "circle") {
        f.path = PathType::circle;
        r.allow(path, pp, {"type", "centre", "radius", "period"});
        f.centre = pair_of(r, path, pp, "centre", f.centre);
        f.radius = r.number(path, pp, "radius", f.radius, 0.0, 2.0);
      } else if (kind == "random_walk") {
        f.path = PathType::random_walk;
        r.allow(path, pp, {"type", "centre", "radius", "speed"});
        f.centre = pair_of(r, path, pp, "centre", f.centre);
        f.radius = r.number(path, pp, "radius", f.radius, 0.0, 2.0);
        f.speed = r.number(path, pp, "speed", f.speed, 0.0, 5.0);
      } else {
        r.fail(path["type"], pp + ".type", "unknown path '" + kind + "' (line, circle, random_walk)");
      }
      f.period = r.number(path, pp, "period", f.period, 0.0, std::nullopt, true);
    }
  } else if (type == "none") {
    st.type = StimulusType::none;
    r.allow(n, p, {"type"});
  } else {
    r.fail(n["type"], p + ".type", "unknown stimulus '" + type + "' (pendulum, step, face, none)");
  }
}

void read_distractor(const YamlReader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node n = root["distractor"];
  if (!n) return;
  const std::string p = "distractor";
  r.allow(n, p, {"enabled", "distance", "start", "speed", "from_u", "to_u", "v"});
  auto& d = s.stimulus.distractor;
  d.enabled = r.flag(n, p, "enabled", true);
  d.distance = r.number(n, p, "distance", d.distance, 0.2, 3.0);
  d.start = r.number(n, p, "start", d.start, 0.0);
  d.speed = r.number(n, p, "speed", d.speed, 0.0);
  d.from_u = r.number(n, p, "from_u", d.from_u);
  d.to_u = r.number(n, p, "to_u", d.to_u);
  d.v = r.number(n, p, "v", d.v);
}

void read_controller(const YamlReader& r, const YAML::Node& root, Scenario& s, const HeadDescription& head) {
  const YAML::Node n = root["controller"];
  if (!n) return;
  const std::string p = "controller";
  if (n.IsScalar()) {
    s.controller.type = r.scalar<std::string>(n, p, "a controller name");
  } else {
    s.controller.type = r.text(n, p, "type", "none");
  }
  const YAML::Node type_node = n.IsMap() ? n["type"] : n;
  if (s.controller.type != "script" && s.controller.type != "none" && s.controller.type != "partitioned")
    r.fail(type_node ? type_node : n, p + ".type",
           "unknown controller '" + s.controller.type + "' (script, partitioned, none)");
  if (!n.IsMap()) return;
  if (s.controller.type == "partitioned") {
    r.allow(n, p, {"type", "predictor", "neck", "neck_compensation", "binocular", "dead_zone_px", "dead_zone_ticks",
                   "gains"});
    auto& o = s.controller.partitioned;
    o.predictor = r.flag(n, p, "predictor", o.predictor);
    o.neck = r.flag(n, p, "neck", o.neck);
    o.neck_compensation = r.flag(n, p, "neck_compensation", o.neck_compensation);
    const std::string bino = r.text(n, p, "binocular", "vergence");
    if (bino == "vergence")
      o.binocular = PartitionedOptions::Binocular::vergence;
    else if (bino == "both_eyes")
      o.binocular = PartitionedOptions::Binocular::both_eyes;
    else if (bino == "none")
      o.binocular = PartitionedOptions::Binocular::none;
    else
      r.fail(n["binocular"], p + ".binocular", "expected vergence, both_eyes or none");
    o.dead_zone_px = r.number(n, p, "dead_zone_px", o.dead_zone_px, 0.0);
    o.dead_zone_ticks = r.number(n, p, "dead_zone_ticks", o.dead_zone_ticks, 0.0);
    if (const YAML::Node g = n["gains"]) {
      const std::string gp = p + ".gains";
      r.allow(g, gp, {"eye_horizontal", "neck_horizontal", "eye_vertical", "neck_vertical", "vergence"});
      auto gains = [&](const char* key, PdGains& out) {
        const auto v = pair_of(r, g, gp, key, Eigen::Vector2d(out.kp, out.kd));
        out = {v.x(), v.y()};
      };
      gains("eye_horizontal", o.eye_horizontal);
      gains("neck_horizontal", o.neck_horizontal);
      gains("eye_vertical", o.eye_vertical);
      gains("neck_vertical", o.neck_vertical);
      gains("vergence", o.vergence);
    }
    return;
  }
  r.allow(n, p, {"type", "steps", "sines"});
  if (s.controller.type == "none" && (n["steps"] || n["sines"]))
    r.fail(n, p, "steps and sines belong to the script controller");
  if (const YAML::Node steps = n["steps"]) {
    if (!steps.IsSequence()) r.fail(steps, p + ".steps", "expected a list");
    for (size_t i = 0; i < steps.size(); ++i) {
      const std::string sp = p + ".steps[" + std::to_string(i) + "]";
      const YAML::Node e = steps[i];
      r.allow(e, sp, {"joint", "t", "deg"});
      if (!e["joint"] || !e["deg"]) r.fail(e, sp, "a step needs joint and deg");
      s.controller.steps.push_back({joint_of(r, e["joint"], sp + ".joint", head), r.number(e, sp, "t", 0.0, 0.0),
                                    deg2rad(r.number(e, sp, "deg", 0.0))});
    }
  }
  if (const YAML::Node sines = n["sines"]) {
    if (!sines.IsSequence()) r.fail(sines, p + ".sines", "expected a list");
    for (size_t i = 0; i < sines.size(); ++i) {
      const std::string sp = p + ".sines[" + std::to_string(i) + "]";
      const YAML::Node e = sines[i];
      r.allow(e, sp, {"joint", "amplitude_deg", "freq_hz", "start", "stop"});
      if (!e["joint"] || !e["amplitude_deg"] || !e["freq_hz"]) r.fail(e, sp, "a sine needs joint, amplitude_deg and freq_hz");
      ScriptSine sine;
      sine.joint = joint_of(r, e["joint"], sp + ".joint", head);
      sine.amplitude = deg2rad(r.number(e, sp, "amplitude_deg", 0.0));
      sine.frequency = r.number(e, sp, "freq_hz", 0.0, 0.0, 50.0, true);
      sine.start = r.number(e, sp, "start", 0.0, 0.0);
      sine.stop = r.number(e, sp, "stop", sine.stop, sine.start);
      s.controller.sines.push_back(sine);
    }
  }
}

void read_tracker(const YamlReader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node t = root["tracker"];
  if (!t) return;
  const std::string p = "tracker";
  auto& tr = s.tracker;
  if (t.IsScalar()) {
    tr.type = r.scalar<std::string>(t, p, "a tracker name");
  } else {
    tr.type = r.text(t, p, "type", tr.type);
  }
  const YAML::Node type_node = t.IsMap() && t["type"] ? t["type"] : t;
  if (tr.type == "truth") {
    if (t.IsMap()) {
      r.allow(t, p, {"type", "noise_px", "delay"});
      tr.truth.noise_px = r.number(t, p, "noise_px", 0.0, 0.0);
      tr.truth.delay = r.number(t, p, "delay", 0.0, 0.0, 5.0);
    }
  } else if (tr.type == "democratic") {
    auto& d = tr.democratic;
    if (t.IsMap()) {
      r.allow(t, p, {"type", "target", "color", "eyes", "disable", "alpha_reliability", "alpha_cue", "threshold"});
      tr.target = r.text(t, p, "target", tr.target);
      if (tr.target != "ball" && tr.target != "face")
        r.fail(t["target"], p + ".target", "unknown target '" + tr.target + "' (ball, face)");
    }
    // The paper's settings for each experiment: blur 5x5/3x3 for the ball, 7x7/5x5 for faces; the colour cue
    // starts at the ball's felt colour or at skin colour.
    if (tr.target == "face") {
      d.motion_blur = 7;
      d.color_blur = 5;
      d.color.rgb = {222, 170, 142};
    }
    if (t.IsMap()) {
      if (const YAML::Node c = t["color"]) {
        if (!c.IsSequence() || c.size() != 3) r.fail(c, p + ".color", "expected [r, g, b] in 0..255");
        for (int i = 0; i < 3; ++i) {
          d.color.rgb[i] = r.scalar<double>(c[i], p + ".color", "a number");
          if (d.color.rgb[i] < 0 || d.color.rgb[i] > 255) r.fail(c[i], p + ".color", "must be in 0..255");
        }
      }
      const std::string eyes = r.text(t, p, "eyes", "dominant");
      if (eyes != "dominant" && eyes != "both") r.fail(t["eyes"], p + ".eyes", "expected dominant or both");
      tr.both_eyes = eyes == "both";
      if (const YAML::Node off = t["disable"]) {
        if (!off.IsSequence()) r.fail(off, p + ".disable", "expected a list of cues");
        for (const auto& cue : off) {
          const auto name = r.scalar<std::string>(cue, p + ".disable", "a cue name");
          int index = -1;
          for (int i = 0; i < 4; ++i)
            if (name == DemocraticTracker::kCueNames[i]) index = i;
          if (index < 0) r.fail(cue, p + ".disable", "unknown cue '" + name + "' (motion, color, shape, prediction)");
          d.disabled[index] = true;
          tr.disabled_cues.push_back(name);
        }
      }
      d.alpha_reliability = r.number(t, p, "alpha_reliability", d.alpha_reliability, 0.0, 1.0);
      d.alpha_cue = r.number(t, p, "alpha_cue", d.alpha_cue, 0.0, 1.0);
      d.detection_threshold = r.number(t, p, "threshold", d.detection_threshold, 0.0, 4.0);
    }
    d.width = 160;
    d.height = 120;
  } else {
    r.fail(type_node, p + ".type", "unknown tracker '" + tr.type + "' (truth, democratic)");
  }
}

}  // namespace

fs::path data_dir() {
  if (const char* env = std::getenv("GAZELAB_DATA_DIR"); env && *env) return env;
  return GAZELAB_DATA_DIR;
}

Scenario load_scenario(const fs::path& file, const std::vector<std::string>& overrides) {
  const YamlReader r(file);
  YAML::Node root = r.load();
  for (const auto& o : overrides) {
    try {
      apply_override(root, o);
    } catch (const ConfigError& e) {
      throw ConfigError(file.string(), 0, e.key(), std::string(e.what()).substr(std::string("--set: ").size()));
    }
  }
  r.allow(root, "", {"name", "head", "initial_pose", "stimulus", "distractor", "cameras", "physics", "latency",
                     "duration", "seed", "tracker", "controller", "controller_start", "rig", "record"});

  Scenario s;
  s.file = file;
  s.name = r.text(root, "", "name", file.stem().string());

  // The head first: later keys are checked against its joints, cameras and off-screen buffer.
  s.head = r.text(root, "", "head", s.head);
  const YAML::Node head_node = root["head"] ? root["head"] : root;
  const fs::path head_value = s.head.ends_with(".xml") ? fs::path(s.head) : fs::path("models/heads") / (s.head + ".xml");
  s.head_file = resolve(head_value, file);
  if (!fs::is_regular_file(s.head_file)) r.fail(head_node, "head", "head model not found: " + s.head_file.string());
  const HeadDescription head = World::describe_head(s.head_file);
  // The safety layer takes its limits from the hardware description beside the model.
  if (!fs::is_regular_file(fs::path(s.head_file).replace_extension(".urdf")))
    r.fail(head_node, "head", "no URDF beside the head model: " + fs::path(s.head_file).replace_extension(".urdf").string());

  if (const YAML::Node pose = root["initial_pose"]) {
    if (!pose.IsMap()) r.fail(pose, "initial_pose", "expected a mapping of joint: degrees");
    for (auto it = pose.begin(); it != pose.end(); ++it) {
      const std::string key = "initial_pose." + it->first.as<std::string>();
      const JointRole role = joint_of(r, it->first, key, head);
      const double q = deg2rad(r.scalar<double>(it->second, key, "degrees"));
      const auto [lo, hi] = head.ranges.at(role);
      if (q < lo - 1e-9 || q > hi + 1e-9)
        r.fail(it->second, key, "outside the joint's range");
      s.initial_pose[role] = q;
    }
  }

  read_stimulus(r, root, s);
  read_distractor(r, root, s);

  if (const YAML::Node c = root["cameras"]) {
    r.allow(c, "cameras", {"width", "height", "fps"});
    s.cameras.width = static_cast<int>(r.number(c, "cameras", "width", s.cameras.width, 1.0));
    s.cameras.height = static_cast<int>(r.number(c, "cameras", "height", s.cameras.height, 1.0));
    s.cameras.fps = r.number(c, "cameras", "fps", s.cameras.fps, 0.0, 1000.0, true);
    const int ow = head.offscreen_width, oh = head.offscreen_height;
    if (s.cameras.width > ow || s.cameras.height > oh) {
      const YAML::Node bad = s.cameras.width > ow ? c["width"] : c["height"];
      r.fail(bad, s.cameras.width > ow ? "cameras.width" : "cameras.height",
             std::to_string(s.cameras.width) + "x" + std::to_string(s.cameras.height) +
                 " is larger than the off-screen buffer " + std::to_string(ow) + "x" + std::to_string(oh) + " of " +
                 s.head_file.string() + " (<visual><global offwidth offheight>)");
    }
  }
  for (const char* eye : {"left_eye", "right_eye"})
    if (!head.camera_fovy.count(eye)) r.fail(head_node, "head", std::string("the head has no camera ") + eye);

  if (const YAML::Node ph = root["physics"]) {
    r.allow(ph, "physics", {"timestep"});
    s.timestep = r.number(ph, "physics", "timestep", s.timestep, 0.0, 0.01, true);
  }
  s.latency = r.number(root, "", "latency", s.latency, 0.0, 1.0);
  s.duration = r.number(root, "", "duration", s.duration, 0.0, 3600.0, true);
  s.controller_start = r.number(root, "", "controller_start", s.controller_start, 0.0, s.duration);
  if (const YAML::Node seed = root["seed"]) s.seed = r.scalar<std::uint64_t>(seed, "seed", "a non-negative integer");

  read_tracker(r, root, s);
  read_controller(r, root, s, head);

  const fs::path rig_value = r.text(root, "", "rig", "rigs/sim.yaml");
  s.rig = resolve(rig_value, file);
  if (!fs::is_regular_file(s.rig)) r.fail(root["rig"] ? root["rig"] : root, "rig", "rig file not found: " + s.rig.string());

  if (const YAML::Node rec = root["record"]) {
    r.allow(rec, "record", {"video", "frames"});
    s.record_video = r.flag(rec, "record", "video", s.record_video);
    s.record_frames = r.flag(rec, "record", "frames", s.record_frames);
  }
  return s;
}

std::string to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "head" << YAML::Value << s.head_file.string();
  out << YAML::Key << "initial_pose" << YAML::Value << YAML::BeginMap;
  for (const auto& [role, q] : s.initial_pose) out << YAML::Key << std::string(role_name(role)) << YAML::Value << rad2deg(q);
  out << YAML::EndMap;
  auto pair = [&](const Eigen::Vector2d& v) { out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << YAML::EndSeq; };
  const auto& st = s.stimulus;
  out << YAML::Key << "stimulus" << YAML::Value << YAML::BeginMap;
  switch (st.type) {
    case StimulusType::pendulum:
      out << YAML::Key << "type" << YAML::Value << "pendulum" << YAML::Key << "length" << YAML::Value << st.pendulum.length
          << YAML::Key << "distance" << YAML::Value << st.pendulum.distance << YAML::Key << "amplitude_px"
          << YAML::Value << st.pendulum.amplitude_px << YAML::Key << "centre_px" << YAML::Value;
      pair(st.pendulum.centre_px);
      break;
    case StimulusType::step:
      out << YAML::Key << "type" << YAML::Value << "step" << YAML::Key << "distance" << YAML::Value << st.step.distance
          << YAML::Key << "offset_px" << YAML::Value;
      pair(st.step.offset_px);
      out << YAML::Key << "approach_px" << YAML::Value;
      pair(st.step.approach_px);
      out << YAML::Key << "approach_time" << YAML::Value << st.step.approach_time;
      break;
    case StimulusType::face: {
      const auto& f = st.face;
      out << YAML::Key << "type" << YAML::Value << "face" << YAML::Key << "distance" << YAML::Value << f.distance;
      out << YAML::Key << "path" << YAML::Value << YAML::BeginMap;
      if (f.path == PathType::line) {
        out << YAML::Key << "type" << YAML::Value << "line" << YAML::Key << "from" << YAML::Value;
        pair(f.from);
        out << YAML::Key << "to" << YAML::Value;
        pair(f.to);
        out << YAML::Key << "period" << YAML::Value << f.period;
      } else {
        out << YAML::Key << "type" << YAML::Value << (f.path == PathType::circle ? "circle" : "random_walk");
        out << YAML::Key << "centre" << YAML::Value;
        pair(f.centre);
        out << YAML::Key << "radius" << YAML::Value << f.radius;
        if (f.path == PathType::circle)
          out << YAML::Key << "period" << YAML::Value << f.period;
        else
          out << YAML::Key << "speed" << YAML::Value << f.speed;
      }
      out << YAML::EndMap;
      break;
    }
    case StimulusType::none:
      out << YAML::Key << "type" << YAML::Value << "none";
      break;
  }
  out << YAML::EndMap;
  const auto& d = st.distractor;
  out << YAML::Key << "distractor" << YAML::Value << YAML::BeginMap << YAML::Key << "enabled" << YAML::Value << d.enabled
      << YAML::Key << "distance" << YAML::Value << d.distance << YAML::Key << "start" << YAML::Value << d.start
      << YAML::Key << "speed" << YAML::Value << d.speed << YAML::Key << "from_u" << YAML::Value << d.from_u << YAML::Key
      << "to_u" << YAML::Value << d.to_u << YAML::Key << "v" << YAML::Value << d.v << YAML::EndMap;
  out << YAML::Key << "cameras" << YAML::Value << YAML::BeginMap << YAML::Key << "width" << YAML::Value << s.cameras.width
      << YAML::Key << "height" << YAML::Value << s.cameras.height << YAML::Key << "fps" << YAML::Value << s.cameras.fps
      << YAML::EndMap;
  out << YAML::Key << "physics" << YAML::Value << YAML::BeginMap << YAML::Key << "timestep" << YAML::Value << s.timestep
      << YAML::EndMap;
  out << YAML::Key << "latency" << YAML::Value << s.latency;
  out << YAML::Key << "duration" << YAML::Value << s.duration;
  out << YAML::Key << "controller_start" << YAML::Value << s.controller_start;
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  out << YAML::Key << "tracker" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value << s.tracker.type;
  if (s.tracker.type == "truth") {
    out << YAML::Key << "noise_px" << YAML::Value << s.tracker.truth.noise_px << YAML::Key << "delay" << YAML::Value
        << s.tracker.truth.delay;
  } else {
    const auto& d = s.tracker.democratic;
    out << YAML::Key << "target" << YAML::Value << s.tracker.target << YAML::Key << "color" << YAML::Value << YAML::Flow
        << YAML::BeginSeq << d.color.rgb[0] << d.color.rgb[1] << d.color.rgb[2] << YAML::EndSeq;
    out << YAML::Key << "eyes" << YAML::Value << (s.tracker.both_eyes ? "both" : "dominant");
    out << YAML::Key << "disable" << YAML::Value << YAML::Flow << s.tracker.disabled_cues;
    out << YAML::Key << "alpha_reliability" << YAML::Value << d.alpha_reliability << YAML::Key << "alpha_cue"
        << YAML::Value << d.alpha_cue << YAML::Key << "threshold" << YAML::Value << d.detection_threshold;
  }
  out << YAML::EndMap;
  out << YAML::Key << "controller" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value
      << s.controller.type;
  if (s.controller.type == "partitioned") {
    const auto& o = s.controller.partitioned;
    out << YAML::Key << "predictor" << YAML::Value << o.predictor << YAML::Key << "neck" << YAML::Value << o.neck
        << YAML::Key << "neck_compensation" << YAML::Value << o.neck_compensation;
    out << YAML::Key << "binocular" << YAML::Value
        << (o.binocular == PartitionedOptions::Binocular::vergence    ? "vergence"
            : o.binocular == PartitionedOptions::Binocular::both_eyes ? "both_eyes"
                                                                       : "none");
    out << YAML::Key << "dead_zone_px" << YAML::Value << o.dead_zone_px << YAML::Key << "dead_zone_ticks" << YAML::Value
        << o.dead_zone_ticks;
    out << YAML::Key << "gains" << YAML::Value << YAML::BeginMap;
    for (auto [key, g] : {std::pair{"eye_horizontal", o.eye_horizontal}, std::pair{"neck_horizontal", o.neck_horizontal},
                          std::pair{"eye_vertical", o.eye_vertical}, std::pair{"neck_vertical", o.neck_vertical},
                          std::pair{"vergence", o.vergence}})
      out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << g.kp << g.kd << YAML::EndSeq;
    out << YAML::EndMap;
  }
  if (!s.controller.steps.empty()) {
    out << YAML::Key << "steps" << YAML::Value << YAML::BeginSeq;
    for (const auto& st2 : s.controller.steps)
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "joint" << YAML::Value << std::string(role_name(st2.joint))
          << YAML::Key << "t" << YAML::Value << st2.t << YAML::Key << "deg" << YAML::Value << rad2deg(st2.angle)
          << YAML::EndMap;
    out << YAML::EndSeq;
  }
  if (!s.controller.sines.empty()) {
    out << YAML::Key << "sines" << YAML::Value << YAML::BeginSeq;
    for (const auto& sn : s.controller.sines)
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "joint" << YAML::Value << std::string(role_name(sn.joint))
          << YAML::Key << "amplitude_deg" << YAML::Value << rad2deg(sn.amplitude) << YAML::Key << "freq_hz"
          << YAML::Value << sn.frequency << YAML::Key << "start" << YAML::Value << sn.start << YAML::Key << "stop"
          << YAML::Value << sn.stop << YAML::EndMap;
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  out << YAML::Key << "rig" << YAML::Value << s.rig.string();
  out << YAML::Key << "record" << YAML::Value << YAML::BeginMap << YAML::Key << "video" << YAML::Value << s.record_video
      << YAML::Key << "frames" << YAML::Value << s.record_frames << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace gazelab
