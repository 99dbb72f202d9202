#include "gazelab/scenario/rig.hpp"

#include <algorithm>

#include "backends.hpp"
#include "yaml_reader.hpp"

namespace gazelab {
namespace {

using detail::YamlReader;

void read_joints(const YamlReader& r, const YAML::Node& actuators, const detail::ActuatorBackend& b, ActuatorRig& a) {
  const std::string p = "actuators.joints";
  const YAML::Node n = actuators["joints"];
  if (!n || !n.IsMap() || n.size() == 0)
    r.fail(n ? n : actuators, p, "a serial backend needs joints: {joint: {channel, ...}}");
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string name = r.key(it->first, p);
    const std::string jp = p + "." + name;
    const YAML::Node j = it->second;
    r.allow(j, jp, {"channel", "neutral", "direction", "per_degree", "table"});
    if (!j["channel"]) r.fail(j, jp + ".channel", "missing");
    JointCalibration c;
    c.joint = name;
    c.line = YamlReader::line(it->first);
    c.channel = static_cast<int>(r.number(j, jp, "channel", 0, 0, b.max_channel));
    c.neutral = r.number(j, jp, "neutral", b.neutral, b.min_value, b.max_value);
    c.direction = r.number(j, jp, "direction", 1.0, -1.0, 1.0);
    if (c.direction != 1.0 && c.direction != -1.0) r.fail(j["direction"], jp + ".direction", "must be 1 or -1");
    c.per_degree = r.number(j, jp, "per_degree", b.per_degree, 0.0, 1000.0, true);
    if (const YAML::Node t = j["table"]) {
      if (!t.IsSequence() || t.size() < 2)
        r.fail(t, jp + ".table", "expected [[deg, value], ...] with two or more rows");
      for (const auto& row : t) {
        if (!row.IsSequence() || row.size() != 2) r.fail(row, jp + ".table", "each row is [deg, value]");
        c.table.emplace_back(r.scalar<double>(row[0], jp + ".table", "a number"),
                             r.scalar<double>(row[1], jp + ".table", "a number"));
      }
      for (size_t i = 1; i < c.table.size(); ++i)
        if (c.table[i].first <= c.table[i - 1].first ||
            (c.table[i].second - c.table[i - 1].second) * (c.table.back().second - c.table.front().second) <= 0)
          r.fail(t[i], jp + ".table", "rows must rise in degrees and run one way in value");
    }
    for (const auto& other : a.joints)
      if (other.channel == c.channel) r.fail(j["channel"], jp + ".channel", "channel already used by " + other.joint);
    a.joints.push_back(c);
  }
}

// A backend is named either as "key: NAME" or as "key: {type: NAME, ...}", among the registered ones.
template <class Entry>
const Entry& backend_of(const YamlReader& r, const YAML::Node& n, const std::string& key,
                        const std::vector<Entry>& available) {
  const YAML::Node type_node = n.IsMap() ? n["type"] : n;
  if (!type_node) r.fail(n, key + ".type", "missing");
  const auto type = r.scalar<std::string>(type_node, n.IsMap() ? key + ".type" : key, "a backend name");
  std::string list;
  for (const auto& e : available) {
    if (e.name == type) return e;
    list += (list.empty() ? "" : ", ") + e.name;
  }
  r.fail(type_node, key, "backend '" + type + "' is not available (available: " + list + ")");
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
  Rig rig;
  rig.file = file;
  rig.head = r.text(root, "", "head", "");
  if (const YAML::Node n = root["actuators"]) {
    auto& a = rig.actuators;
    const auto& b = backend_of(r, n, "actuators", detail::actuator_backends());
    a.type = b.name;
    a.line = YamlReader::line(n);
    if (n.IsMap()) {
      if (b.simulated) {
        r.allow(n, "actuators", {"type"});
      } else {
        r.allow(n, "actuators", {"type", "port", "baud", "device", "update_period", "joints"});
        if (!n["port"]) r.fail(n, "actuators.port", "missing (a serial device, or emulated)");
        a.port = r.text(n, "actuators", "port", "");
        a.baud = static_cast<int>(r.number(n, "actuators", "baud", a.baud, 300, 4000000));
        if (!b.bauds.empty() && std::find(b.bauds.begin(), b.bauds.end(), a.baud) == b.bauds.end()) {
          std::string rates;
          for (int baud : b.bauds) rates += (rates.empty() ? "" : " or ") + std::to_string(baud);
          r.fail(n["baud"], "actuators.baud", "the " + b.name + " board runs at " + rates + " baud");
        }
        if (n["device"]) {
          if (!b.device_numbers)
            r.fail(n["device"], "actuators.device", "the " + b.name + " board has no device numbers");
          a.device = static_cast<int>(r.number(n, "actuators", "device", 12, 0, 127));
        }
        a.update_period = r.number(n, "actuators", "update_period", a.update_period, 0.0, 1.0, true);
        a.joints_line = YamlReader::line(n["joints"] ? n["joints"] : n);
        read_joints(r, n, b, a);
      }
    } else if (!b.simulated) {
      r.fail(n, "actuators", "a serial backend needs {type, port, joints}");
    }
  }
  if (const YAML::Node n = root["cameras"]) {
    auto& c = rig.cameras;
    const auto& src = backend_of(r, n, "cameras", detail::camera_sources());
    c.type = src.name;
    c.line = YamlReader::line(n);
    if (n.IsMap()) {
      const std::string list = src.list_key;
      if (src.simulated) {
        r.allow(n, "cameras", {"type"});
      } else {
        r.allow(n, "cameras", {"type", list});
        const YAML::Node s = n[list];
        if (!s || !s.IsSequence() || s.size() < 1)
          r.fail(s ? s : n, std::string("cameras.") + list,
                 "expected a list, one per camera of the head, in its order");
        for (const auto& e : s) c.sources.push_back(r.scalar<std::string>(e, std::string("cameras.") + list, "a path"));
      }
    } else if (!src.simulated) {
      r.fail(n, "cameras", "a real camera source needs {type, " + src.list_key + "}");
    }
  }
  return rig;
}

}  // namespace gazelab
