#pragma once
// A rig file: where commands go and where images come from (the backend switch).

#include <filesystem>
#include <string>

namespace gazelab {

struct Rig {
  std::filesystem::path file;
  std::string actuators = "sim";
  std::string cameras = "sim";
};

// Throws ConfigError naming file, line and key.
Rig load_rig(const std::filesystem::path& file);

}  // namespace gazelab
