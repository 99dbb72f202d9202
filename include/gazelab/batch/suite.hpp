#pragma once
// `gazelab test`: runs scenarios, each in its own process, evaluates their `expect:` conditions on the metrics of
// their runs, prints a table and writes JUnit XML for CI systems.

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace gazelab {

struct SuiteOptions {
  std::vector<std::string> inputs;  // scenario files and folders of them (their *.yaml, in name order)
  std::string rig;                  // --rig for every scenario (empty: each its own)
  std::vector<std::string> sets;    // --set for every scenario
  long long seed = -1;
  std::filesystem::path junit;  // empty: none
  std::filesystem::path out;    // where the run folders go (empty: runs/test-DATE-TIME)
  int jobs = 1;
  double timeout_s = 0.0;  // > 0: a scenario whose run takes longer (wall clock) is stopped and counts as an error
  bool keep = false;       // keep the run folders of passing scenarios too
};

// The scenario files the inputs name. Throws ConfigError for an input that is neither a file nor a folder, or a
// folder without scenarios.
std::vector<std::filesystem::path> scenario_files(const std::vector<std::string>& inputs);

// The local time in strftime's format (default 20261215-043705, as run folders are named).
std::string time_stamp(const char* format = "%Y%m%d-%H%M%S");

// Creates a new folder: path itself, or path-2, path-3, ... when taken (decided by the creation, which is atomic).
std::filesystem::path create_fresh_dir(const std::filesystem::path& path);

// Checks every scenario first (bad input throws ConfigError before anything runs), then runs them. Returns 0 when
// every expectation holds, 1 when one fails or a run fails, 130 when interrupted.
int run_suite(const SuiteOptions& options, std::ostream& out, const std::atomic<bool>* interrupt);

}  // namespace gazelab
