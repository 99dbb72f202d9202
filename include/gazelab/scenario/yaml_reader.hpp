#pragma once
// Reading YAML with the file, line and key of every problem: shared by scenario and rig files.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gazelab/core/error.hpp"

namespace gazelab::detail {

// What a path names, asked without throwing: a path the system cannot even look up (too long, a file where a folder
// should be) names nothing, so that input files report "not found" with file and key, never a filesystem_error.
inline bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}
inline bool is_folder(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_directory(p, ec);
}
inline bool exists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec);
}

class YamlReader {
 public:
  explicit YamlReader(std::filesystem::path file) : file_(std::move(file)) {}

  // Parses the whole file; a syntax error names its line.
  YAML::Node load() const {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(file_, ec);
    if (!fs::exists(st)) throw ConfigError(file_.string(), 0, "", "file not found");
    if (fs::is_directory(st)) throw ConfigError(file_.string(), 0, "", "is a folder: give a YAML file");
    if (!fs::is_regular_file(st)) throw ConfigError(file_.string(), 0, "", "not a regular file: give a YAML file");
    try {
      YAML::Node root = YAML::LoadFile(file_.string());
      if (!root.IsMap()) throw ConfigError(file_.string(), line(root), "", "expected a mapping of keys at the top");
      return root;
    } catch (const YAML::ParserException& e) {
      throw ConfigError(file_.string(), e.mark.line + 1, "", "malformed YAML: " + e.msg);
    } catch (const YAML::BadFile&) {
      throw ConfigError(file_.string(), 0, "", "cannot read the file");
    }
  }

  static int line(const YAML::Node& node) {
    const YAML::Mark m = node.Mark();
    return m.is_null() ? 0 : m.line + 1;
  }

  // Keys set on the command line (--set key.path=value): their values have no line in the file.
  void set_overridden(std::vector<std::string> paths) { overridden_ = std::move(paths); }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message) const {
    int l = line(node);
    for (const auto& p : overridden_)
      if (key == p || key.starts_with(p + ".") || key.starts_with(p + "[")) l = 0;
    throw ConfigError(file_.string(), l, key, l == 0 ? message + " (set on the command line)" : message);
  }

  // Rejects keys outside the allowed set, at the offending key's own line.
  void allow(const YAML::Node& map, const std::string& path, std::initializer_list<std::string_view> keys) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping");
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = this->key(it->first, path);
      bool known = false;
      for (auto k : keys) known = known || k == key;
      if (!known) {
        std::string list;
        for (auto k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(it->first, join(path, key), "unknown key (known here: " + list + ")");
      }
    }
  }

  // A mapping's key as text; a key that is not a plain word (a list, a mapping) fails at its line.
  std::string key(const YAML::Node& k, const std::string& path) const {
    if (!k.IsScalar()) fail(k, path, "expected a plain key here, got a " + std::string(k.IsMap() ? "mapping" : "list"));
    return k.Scalar();
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  template <typename T>
  T scalar(const YAML::Node& node, const std::string& key, const char* what) const {
    if (!node.IsScalar()) fail(node, key, std::string("expected ") + what);
    try {
      return node.as<T>();
    } catch (const YAML::BadConversion&) {
      fail(node, key, std::string("expected ") + what + ", got '" + node.Scalar() + "'");
    }
  }

  double number(const YAML::Node& map, const std::string& path, const char* key, double fallback,
                std::optional<double> min = std::nullopt, std::optional<double> max = std::nullopt,
                bool min_exclusive = false) const {
    const YAML::Node n = map[key];
    if (!n) return fallback;
    return checked(n, join(path, key), min, max, min_exclusive);
  }

  // A number in range, or a message naming the key.
  double checked(const YAML::Node& n, const std::string& k, std::optional<double> min = std::nullopt,
                 std::optional<double> max = std::nullopt, bool min_exclusive = false) const {
    const double v = scalar<double>(n, k, "a number");
    if (min && (v < *min || (min_exclusive && v == *min)))
      fail(n, k,
           "must be " + std::string(min_exclusive ? "greater than " : "at least ") + fmt(*min) + ", got " + n.Scalar());
    if (max && v > *max) fail(n, k, "must be at most " + fmt(*max) + ", got " + n.Scalar());
    return v;
  }

  // [x, y]
  Eigen::Vector2d pair(const YAML::Node& n, const std::string& k) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, k, "expected [x, y]");
    return {scalar<double>(n[0], k, "a number"), scalar<double>(n[1], k, "a number")};
  }

  std::string text(const YAML::Node& map, const std::string& path, const char* key, const std::string& fallback) const {
    const YAML::Node n = map[key];
    if (!n) return fallback;
    return scalar<std::string>(n, join(path, key), "a string");
  }

  bool flag(const YAML::Node& map, const std::string& path, const char* key, bool fallback) const {
    const YAML::Node n = map[key];
    if (!n) return fallback;
    return scalar<bool>(n, join(path, key), "true or false");
  }

  const std::filesystem::path& file() const { return file_; }

 private:
  static std::string fmt(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

  std::filesystem::path file_;
  std::vector<std::string> overridden_;
};

}  // namespace gazelab::detail
