#pragma once
// Runs a shipped scenario in-process and keeps every frame's log values by column name, for scenario tests.

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gazelab/core/units.hpp"
#include "gazelab/loop/runner.hpp"
#include "test_support.hpp"

namespace gazelab::test {

struct ScenarioTrace {
  Scenario scenario;
  std::map<std::string, std::vector<double>> columns;  // degrees for joints, pixels, as in log.csv
  const std::vector<double>& operator[](const std::string& name) const { return columns.at(name); }
  size_t size() const { return columns.at("t").size(); }
  // First frame index at or after time t.
  size_t at(double t) const {
    const auto& ts = columns.at("t");
    return static_cast<size_t>(std::lower_bound(ts.begin(), ts.end(), t - 1e-9) - ts.begin());
  }
};

// Keeps the run's summary.json too when summary is given.
inline ScenarioTrace run_trace(const std::string& scenario, const std::vector<std::string>& sets,
                               const std::string& rig, nlohmann::json* summary) {
  ScenarioTrace tr;
  tr.scenario = load_scenario(data_dir() / "scenarios" / scenario, sets);
  if (!rig.empty()) tr.scenario.rig = data_dir() / "rigs" / rig;
  const auto dir = scratch_dir("trace");
  RunOptions options{.out_dir = dir / "run", .observer_reads_images = false};
  options.on_frame = [&](const FrameRecord& r) {
    tr.columns["t"].push_back(r.row.t);
    for (size_t i = 0; i < r.roles.size(); ++i) {
      const std::string role(r.roles[i]);
      tr.columns[role + "_cmd"].push_back(rad2deg(r.row.command[i]));
      tr.columns[role + "_pos"].push_back(rad2deg(r.row.position[i]));
    }
    for (size_t e = 0; e < tr.scenario.head.cameras.size(); ++e) {
      const double nan = std::nan("");
      const std::string prefix = tr.scenario.head.cameras[e].log_prefix;
      tr.columns[prefix + "_truth_x"].push_back(r.row.truth[e] ? r.row.truth[e]->x() : nan);
      tr.columns[prefix + "_truth_y"].push_back(r.row.truth[e] ? r.row.truth[e]->y() : nan);
      tr.columns[prefix + "_est_x"].push_back(r.row.estimate[e] ? r.row.estimate[e]->x() : nan);
      tr.columns[prefix + "_est_y"].push_back(r.row.estimate[e] ? r.row.estimate[e]->y() : nan);
    }
    for (size_t i = 0; i < r.extra_names.size(); ++i) tr.columns[r.extra_names[i]].push_back(r.row.extra[i]);
  };
  run_scenario(tr.scenario, load_rig(tr.scenario.rig), options);
  if (summary) *summary = nlohmann::json::parse(read_file(dir / "run/summary.json"));
  std::filesystem::remove_all(dir);
  return tr;
}

inline ScenarioTrace run_trace(const std::string& scenario, const std::vector<std::string>& sets = {},
                               const std::string& rig = "") {
  return run_trace(scenario, sets, rig, nullptr);
}

}  // namespace gazelab::test
