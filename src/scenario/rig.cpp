#include "gazelab/scenario/rig.hpp"

#include "yaml_reader.hpp"

namespace gazelab {

Rig load_rig(const std::filesystem::path& file) {
  const detail::YamlReader r(file);
  const YAML::Node root = r.load();
  r.allow(root, "", {"actuators", "cameras"});
  Rig rig;
  rig.file = file;
  // Either "actuators: sim" or "actuators: {type: sim, ...}"; real backends add their keys to the mapping form.
  auto backend = [&](const char* key, std::string& out) {
    const YAML::Node n = root[key];
    if (!n) return;
    const YAML::Node type_node = n.IsMap() ? n["type"] : n;
    if (n.IsMap()) r.allow(n, key, {"type"});
    if (!type_node) r.fail(n, std::string(key) + ".type", "missing");
    out = r.scalar<std::string>(type_node, n.IsMap() ? std::string(key) + ".type" : key, "a backend name");
    if (out != "sim")
      r.fail(type_node, key, "backend '" + out + "' is not available in this build (available: sim)");
  };
  backend("actuators", rig.actuators);
  backend("cameras", rig.cameras);
  return rig;
}

}  // namespace gazelab
