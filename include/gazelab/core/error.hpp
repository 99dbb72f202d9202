#pragma once
// The one error type for bad input (scenario, rig, model): it names the file, the line and the key.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace gazelab {

class ConfigError : public std::runtime_error {
 public:
  // line is 1-based; 0 means the file as a whole.
  ConfigError(std::string file, int line, std::string key, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

// Creates dir (and its parents) for an output the user named with option (--out, --junit): a path that cannot be
// created is bad input, a ConfigError naming the path (shown) and why, not a raw filesystem exception.
void create_output_dir(const std::filesystem::path& dir, const std::string& option,
                       const std::filesystem::path& shown = {});

}  // namespace gazelab
