#pragma once
// Helpers shared by the tests: scratch folders, a world with one stimulus, running the gazelab binary.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "gazelab/scenario/scenario.hpp"
#include "gazelab/sim/stimuli.hpp"
#include "gazelab/sim/world.hpp"

namespace gazelab::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  static std::random_device rd;
  auto dir = std::filesystem::temp_directory_path() / ("gazelab-test-" + name + "-" + std::to_string(rd()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path uc9_head() { return data_dir() / "models/heads/uc9.xml"; }

inline std::unique_ptr<World> make_world(const StimulusSpec& stimulus, double timestep = 0.001) {
  return std::make_unique<World>(SceneSpec{.models_dir = data_dir() / "models",
                                           .head_file = uc9_head(),
                                           .stimulus_mjcf = Stimuli::mjcf(stimulus),
                                           .timestep = timestep});
}

// The head in its room with no stimulus.
inline std::unique_ptr<World> empty_world() {
  StimulusSpec none;
  none.type = StimulusType::none;
  return make_world(none);
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Process {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the gazelab binary with arguments (shell-quoted by the caller) and collects its output.
inline Process run_gazelab(const std::string& args) {
  Process p;
  const std::string cmd = std::string(GAZELAB_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return p;
  std::array<char, 4096> buf{};
  while (size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) p.output.append(buf.data(), n);
  const int status = pclose(pipe);
  p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return p;
}

}  // namespace gazelab::test
