#include "gazelab/scenario/catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "gazelab/core/error.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace gazelab {
namespace fs = std::filesystem;
namespace {

// The files or folders matching `want` in `sub` of each data folder, by name; the first folder's win.
template <class Want>
std::map<std::string, fs::path> gather(const fs::path& near, const fs::path& sub, Want want) {
  std::map<std::string, fs::path> found;
  for (const auto& dir : data_folders(near / ".")) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir / sub, ec)) {
      const auto name = want(e.path());
      if (!name.empty() && !found.count(name)) found[name] = e.path();
    }
  }
  return found;
}

std::string shown(const fs::path& p) { return p.lexically_normal().string(); }

// A file's leading comment (its first comment lines, without the #), cut at a word near 110 characters.
std::string leading_comment(const fs::path& file) {
  std::ifstream in(file);
  std::string line, text;
  while (text.size() <= 110 && std::getline(in, line) && line.rfind('#', 0) == 0) {
    const auto start = line.find_first_not_of("# ");
    if (start == std::string::npos) break;
    if (!text.empty()) text += ' ';
    text += line.substr(start);
  }
  if (text.size() > 110) text = text.substr(0, text.rfind(' ', 106)) + " ...";
  return text;
}

std::string modes(const JointSpec& j) {
  std::string out;
  for (const auto m : j.commands)
    out += std::string(out.empty() ? "" : "+") + (m == CommandMode::position ? "position" : "velocity");
  return out;
}

}  // namespace

std::string describe_heads(const fs::path& near) {
  const auto heads = gather(near, "models/heads", [](const fs::path& p) {
    return fs::is_regular_file(p / "head.yaml") ? p.filename().string() : std::string();
  });
  std::string out = "heads (scenario: head; gazelab list joints --head NAME):\n";
  for (const auto& [name, folder] : heads) {
    try {
      const HeadSpec h = load_head(folder.string());
      std::string cams;
      for (const auto& c : h.cameras) cams += (cams.empty() ? "" : ", ") + c.name + (c.dominant ? " (dominant)" : "");
      out += "  " + name + ": " + std::to_string(h.joints.size()) + " joints, cameras " + cams + "\n    " +
             shown(folder) + "\n";
    } catch (const std::exception& e) {
      out += "  " + name + ": does not load: " + e.what() + "\n";
    }
  }
  return out;
}

std::string describe_scenarios(const fs::path& near) {
  const auto files = gather(near, "scenarios", [](const fs::path& p) {
    return p.extension() == ".yaml" && fs::is_regular_file(p) ? p.stem().string() : std::string();
  });
  std::string out = "scenarios (gazelab run FILE):\n";
  for (const auto& [name, file] : files) {
    std::string what;
    try {
      const Scenario s = load_scenario(file);
      char buf[160];
      std::snprintf(buf, sizeof buf, "head %s, %g s, tracker %s, controller %s", s.head.name.c_str(), s.duration,
                    s.tracker.type.c_str(), s.controller.type.c_str());
      what = buf;
    } catch (const std::exception& e) {
      what = std::string("does not load: ") + e.what();
    }
    out += "  " + name + ": " + what + "\n    " + shown(file) + "\n";
    if (const auto c = leading_comment(file); !c.empty()) out += "    " + c + "\n";
  }
  return out;
}

std::string describe_joints(const std::string& head, const fs::path& near) {
  const HeadSpec h = load_head(head, near / ".");
  std::string out = "head " + h.name + " (" + shown(h.description) + "): joints\n";
  char buf[256];
  for (const auto& j : h.joints) {
    const std::string part = j.part == Part::camera ? "camera " + j.camera : part_name(j.part);
    std::snprintf(buf, sizeof buf, "  %-16s %-20s %-6s %8.2f .. %7.2f %s  %s, actuator %s\n", j.name.c_str(),
                  part.c_str(), axis_name(j.axis), j.axis == Axis::zoom ? j.lower : rad2deg(j.lower),
                  j.axis == Axis::zoom ? j.upper : rad2deg(j.upper), j.axis == Axis::zoom ? "  " : "deg",
                  modes(j).c_str(), j.actuator.c_str());
    out += buf;
  }
  out += "cameras\n";
  for (const auto& c : h.cameras) {
    std::snprintf(buf, sizeof buf, "  %-16s %dx%d at %g Hz, %s, vertical field of view %.1f deg%s\n", c.name.c_str(),
                  c.width, c.height, c.fps, c.projection.c_str(), rad2deg(c.fovy), c.dominant ? ", dominant" : "");
    out += buf;
  }
  return out;
}

}  // namespace gazelab
