#include "gazelab/scenario/rig.hpp"

#include <algorithm>

#include "backends.hpp"
#include "schema.hpp"

namespace gazelab {
namespace {

using detail::ReadContext;
using detail::Schema;
using detail::YamlReader;

// One joint's calibration, in the backend's values.
Schema<JointCalibration> calibration_schema(const detail::ActuatorBackend& b) {
  auto s = Schema<JointCalibration>();
  if (b.axes)
    s.choice(
        "axis", [](auto& c) -> Axis& { return c.axis; },
        std::vector<std::pair<std::string, Axis>>{{"pan", Axis::pan}, {"tilt", Axis::tilt}, {"zoom", Axis::zoom}});
  return s
      .number(
          b.channel_key, [](auto& c) -> int& { return c.channel; }, b.min_channel, b.max_channel)
      .number(
          b.neutral_key, [](auto& c) -> double& { return c.neutral; }, b.min_value, b.max_value)
      .custom(
          "direction",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, JointCalibration& j) {
            j.direction = c.r.checked(n, k);
            if (j.direction != 1.0 && j.direction != -1.0) c.r.fail(n, k, "must be 1 or -1");
          },
          [](YAML::Emitter& out, const JointCalibration& j) { out << j.direction; })
      .number(
          "per_degree", [](auto& c) -> double& { return c.per_degree; }, 0.0, 1000.0, true)
      .custom(
          "table",
          [b](const ReadContext& c, const YAML::Node& t, const std::string& k, JointCalibration& j) {
            // [] is no table: the linear calibration.
            if (!t.IsSequence() || t.size() == 1) c.r.fail(t, k, "expected [[deg, value], ...] with two or more rows");
            if (!b.tables && t.size() > 0) c.r.fail(t, k, "the " + b.name + " backend takes a linear calibration only");
            for (const auto& row : t) {
              const Eigen::Vector2d v = c.r.pair(row, k);
              j.table.emplace_back(v.x(), v.y());
            }
            for (size_t i = 1; i < j.table.size(); ++i)
              if (j.table[i].first <= j.table[i - 1].first ||
                  (j.table[i].second - j.table[i - 1].second) * (j.table.back().second - j.table.front().second) <= 0)
                c.r.fail(t[i], k, "rows must rise in degrees and run one way in value");
          },
          [](YAML::Emitter& out, const JointCalibration& j) {
            out << YAML::Flow << YAML::BeginSeq;
            for (const auto& [deg, value] : j.table)
              out << YAML::Flow << YAML::BeginSeq << deg << value << YAML::EndSeq;
            out << YAML::EndSeq;
          });
}

// One fault on the line. `on` means nothing to a stall or a close (both cut both ways), so a rig that gives one is
// told; `times` counts transfers, `seconds` is a delay's lateness or a stall's length.
Schema<LineFault> fault_schema() {
  using K = LineFault::Kind;
  Schema<LineFault> s;
  s.choice(
       "fault", [](auto& f) -> K& { return f.kind; },
       std::vector<std::pair<std::string, K>>{{"drop", K::drop},
                                              {"corrupt", K::corrupt},
                                              {"duplicate", K::duplicate},
                                              {"delay", K::delay},
                                              {"stall", K::stall},
                                              {"close", K::close}})
      .choice(
          "on", [](auto& f) -> LineFault::Direction& { return f.on; },
          std::vector<std::pair<std::string, LineFault::Direction>>{{"commands", LineFault::Direction::commands},
                                                                    {"replies", LineFault::Direction::replies}})
      .number(
          "at", [](auto& f) -> double& { return f.at; }, 0.0, 1e6)
      .number(
          "times", [](auto& f) -> int& { return f.times; }, 1, 1000000)
      .number(
          "seconds", [](auto& f) -> double& { return f.seconds; }, 0.0, 3600.0, true);
  return s;
}

// A serial board's line and its joints' calibrations.
Schema<ActuatorRig> serial_schema(const detail::ActuatorBackend& b) {
  auto calibration = std::make_shared<Schema<JointCalibration>>(calibration_schema(b));
  Schema<ActuatorRig> s;
  s.text("port", [](auto& a) -> std::string& { return a.port; })
      .custom(
          "baud",
          [b](const ReadContext& c, const YAML::Node& n, const std::string& k, ActuatorRig& a) {
            a.baud = static_cast<int>(c.r.checked(n, k, 300, 4500000));
            if (!b.bauds.empty() && std::find(b.bauds.begin(), b.bauds.end(), a.baud) == b.bauds.end()) {
              std::string rates;
              for (int baud : b.bauds) rates += (rates.empty() ? "" : " or ") + std::to_string(baud);
              c.r.fail(n, k, "the " + b.name + " board runs at " + rates + " baud");
            }
          },
          [](YAML::Emitter& out, const ActuatorRig& a) { out << a.baud; });
  if (b.watchdog)
    s.number(
        "watchdog_ms", [](auto& a) -> double& { return a.watchdog_ms; }, 0.0, 2540.0);
  if (b.device_numbers)
    s.custom(
        "device",
        [](const ReadContext& c, const YAML::Node& n, const std::string& k, ActuatorRig& a) {
          if (n.IsNull()) return a.device.reset();  // the compact protocol
          a.device = static_cast<int>(c.r.checked(n, k, 0, 127));
        },
        [](YAML::Emitter& out, const ActuatorRig& a) {
          if (a.device)
            out << *a.device;
          else
            out << YAML::Null;
        });
  s.number(
       "update_period", [](auto& a) -> double& { return a.update_period; }, 0.0, 1.0, true)
      .number(
          "retries", [](auto& a) -> int& { return a.retries; }, 0, 10)
      .list("faults", [](auto& a) -> std::vector<LineFault>& { return a.faults; }, fault_schema(), {"fault", "at"})
      .custom(
          "joints",
          [calibration, b](const ReadContext& c, const YAML::Node& n, const std::string& k, ActuatorRig& a) {
            if (!n.IsMap() || n.size() == 0)
              c.r.fail(n, k, "a serial backend needs joints: {joint: {" + b.channel_key + ", ...}}");
            a.joints_line = YamlReader::line(n);
            for (auto it = n.begin(); it != n.end(); ++it) {
              // The backend's neutral and scale unless the joint says otherwise.
              JointCalibration j;
              j.neutral = b.neutral;
              j.per_degree = b.per_degree;
              j.joint = c.r.key(it->first, k);
              j.line = YamlReader::line(it->first);
              const std::string jk = k + "." + j.joint;
              const std::string& ch = b.channel_key;
              if (!it->second.IsMap() || !it->second[ch]) c.r.fail(it->second, jk + "." + ch, "missing");
              if (b.axes && !it->second["axis"]) c.r.fail(it->second, jk + ".axis", "missing (pan, tilt or zoom)");
              calibration->read(c, it->second, jk, j);
              // A zoom is normalised (0 wide, 1 optical tele), linear in the camera's own zoom position.
              if (j.axis == Axis::zoom)
                for (const std::string& key : {b.neutral_key, std::string("direction"), std::string("per_degree")})
                  if (it->second[key]) c.r.fail(it->second[key], jk + "." + key, "a zoom joint takes no calibration");
              for (const auto& other : a.joints)
                if (other.channel == j.channel && other.axis == j.axis)
                  c.r.fail(it->second[ch], jk + "." + ch,
                           b.axes ? ch + " " + std::to_string(j.channel) + " already has its " + axis_name(j.axis) +
                                        " on " + other.joint
                                  : ch + " already used by " + other.joint);
              a.joints.push_back(j);
            }
          },
          [calibration, b](YAML::Emitter& out, const ActuatorRig& a) {
            out << YAML::BeginMap;
            for (const auto& j : a.joints) {
              out << YAML::Key << j.joint << YAML::Value << YAML::Flow;
              if (j.axis == Axis::zoom)
                out << YAML::BeginMap << YAML::Key << "axis" << YAML::Value << axis_name(j.axis) << YAML::Key
                    << b.channel_key << YAML::Value << j.channel << YAML::EndMap;
              else
                calibration->write(out, j);
            }
            out << YAML::EndMap;
          });
  return s;
}

// Every backend's keys: the serial board's (none for the simulated drives), then the safety layer's watchdog.
Schema<ActuatorRig> actuator_schema(const detail::ActuatorBackend& b) {
  Schema<ActuatorRig> s = b.simulated ? Schema<ActuatorRig>() : serial_schema(b);
  s.number(
       "stale_after_ms", [](auto& a) -> double& { return a.stale_after_ms; }, 1.0, 60000.0)
      .doc("ms", "the safety layer's watchdog: this long without a command, it holds the joints and stops the backend");
  return s;
}

Schema<CameraRig> camera_schema(const detail::CameraSource& src) {
  Schema<CameraRig> s;
  if (src.simulated) return s;
  return s.custom(
      src.list_key,
      [](const ReadContext& c, const YAML::Node& n, const std::string& k, CameraRig& r) {
        if (!n.IsSequence() || n.size() < 1)
          c.r.fail(n, k, "expected a list, one per camera of the head, in its order");
        for (const auto& e : n) r.sources.push_back(c.r.scalar<std::string>(e, k, "a path"));
      },
      [](YAML::Emitter& out, const CameraRig& r) { out << YAML::Flow << r.sources; });
}

// A backend is named either as "key: NAME" or as "key: {type: NAME, ...}", among the registered ones.
template <class Entry>
const Entry& backend_of(const YamlReader& r, const YAML::Node& n, const std::string& key,
                        const std::vector<Entry>& available) {
  const YAML::Node type_node = n.IsMap() ? n["type"] : n;
  if (!type_node) r.fail(n, key + ".type", "missing");
  const auto type = r.scalar<std::string>(type_node, n.IsMap() ? key + ".type" : key, "a backend name");
  if (const Entry* e = detail::find_named(available, type)) return *e;
  r.fail(type_node, key, "backend '" + type + "' is not available (available: " + detail::names_of(available) + ")");
}

const HeadSpec& no_head() {
  static const HeadSpec none;
  return none;
}

}  // namespace

bool ActuatorRig::simulated() const { return detail::actuator_backend(type).simulated; }
bool ActuatorRig::drives_simulation() const { return detail::actuator_backend(type).drives_simulation; }
bool CameraRig::simulated() const { return detail::camera_source(type).simulated; }
bool CameraRig::devices() const { return detail::camera_source(type).devices; }

Rig load_rig(const std::filesystem::path& file) {
  const YamlReader r(file);
  const YAML::Node root = r.load();
  r.allow(root, "", {"head", "actuators", "cameras"});
  const ReadContext ctx{r, no_head()};
  Rig rig;
  rig.file = file;
  rig.head = r.text(root, "", "head", "");
  if (const YAML::Node n = root["actuators"]) {
    auto& a = rig.actuators;
    const auto& b = backend_of(r, n, "actuators", detail::actuator_backends());
    a.type = b.name;
    a.line = YamlReader::line(n);
    if (!b.simulated) {
      if (!n.IsMap()) r.fail(n, "actuators", "a serial backend needs {type, port, joints}");
      for (const char* key : {"port", "joints"})
        if (!n[key]) r.fail(n, std::string("actuators.") + key, "missing");
      actuator_schema(b).read(ctx, n, "actuators", a, {"type"});
      if (const YAML::Node faults = n["faults"]) {
        if (!a.faults.empty() && !a.emulated())
          r.fail(faults, "actuators.faults",
                 "faults are injected on an emulated line only (port: emulated): on a real head a corrupted command "
                 "moves it");
        for (size_t i = 0; i < a.faults.size(); ++i) {
          a.faults[i].line = YamlReader::line(faults[i]);
          // (on: commands, the default, is what a stall or close is written back with)
          if (a.faults[i].both_ways() && a.faults[i].on == LineFault::Direction::replies)
            r.fail(faults[i]["on"], "actuators.faults[" + std::to_string(i) + "].on",
                   "a " + fault_name(a.faults[i].kind) + " cuts the line both ways");
        }
      }
    } else if (n.IsMap()) {
      actuator_schema(b).read(ctx, n, "actuators", a, {"type"});
    }
  }
  if (const YAML::Node n = root["cameras"]) {
    auto& c = rig.cameras;
    const auto& src = backend_of(r, n, "cameras", detail::camera_sources());
    c.type = src.name;
    c.line = YamlReader::line(n);
    if (!src.simulated && (!n.IsMap() || !n[src.list_key]))
      r.fail(n, "cameras." + src.list_key, "a " + src.name + " camera source needs " + src.list_key + ": [...]");
    if (n.IsMap()) camera_schema(src).read(ctx, n, "cameras", c, {"type"});
  }
  return rig;
}

std::string to_yaml(const Rig& rig) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::BeginMap;
  if (!rig.head.empty()) out << YAML::Key << "head" << YAML::Value << rig.head;
  out << YAML::Key << "actuators" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value
      << rig.actuators.type;
  const auto& b = detail::actuator_backend(rig.actuators.type);
  actuator_schema(b).write_keys(out, rig.actuators);
  out << YAML::EndMap;
  out << YAML::Key << "cameras" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value
      << rig.cameras.type;
  camera_schema(detail::camera_source(rig.cameras.type)).write_keys(out, rig.cameras);
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace gazelab
