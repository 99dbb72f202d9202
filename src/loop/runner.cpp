#include "gazelab/loop/runner.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "gazelab/core/error.hpp"
#include "gazelab/core/version.hpp"
#include "gazelab/loop/loop.hpp"
#include "gazelab/report/report_builder.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/vision/tracker.hpp"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

RunSummary run_in(const Scenario& s, const Rig& rig, const fs::path& dir, const RunOptions& options) {
  Loop loop(s, rig, dir, options);
  while (loop.running()) loop.step();
  return loop.finish();
}

// The line of a serial board: the faults injected and what each did, what the backend and the device noticed, and
// how the run came out.
nlohmann::ordered_json line_json(const RunSummary::Line& line, const std::string& note) {
  nlohmann::ordered_json j;
  j["faults"] = nlohmann::ordered_json::array();
  for (const auto& [f, hits] : line.faults) {
    nlohmann::ordered_json e;
    e["fault"] = fault_name(f.kind);
    if (!f.both_ways()) e["on"] = direction_name(f.on);
    e["at"] = f.at;
    if (!f.both_ways()) e["times"] = f.times;
    if (f.kind == LineFault::Kind::delay || f.kind == LineFault::Kind::stall) e["seconds"] = f.seconds;
    e["what"] = describe(f);
    e["transfers_hit"] = hits.transfers;
    e["bytes_hit"] = hits.bytes;
    j["faults"].push_back(e);
  }
  j["host_detected"] = nlohmann::ordered_json::object();
  for (const auto& [what, n] : line.host) j["host_detected"][what] = n;
  j["device_detected"] = nlohmann::ordered_json::object();
  for (const auto& [what, n] : line.device) j["device_detected"][what] = n;
  j["outcome"] = stopped_early(note) ? "stopped" : "ran to the end";
  j["rest"] = line.rest;
  if (line.top_speed_after_deg_s)
    j["after_stop"] = {{"seconds", 0.5}, {"top_joint_speed_deg_s", *line.top_speed_after_deg_s}};
  return j;
}

}  // namespace

void check_rig(const Scenario& s, const Rig& rig) {
  const std::string file = rig.file.string();
  if (rig.cameras.simulated() && !rig.actuators.simulated() && !rig.actuators.emulated())
    throw ConfigError(file, rig.cameras.line, "cameras",
                      "a real board moves a real head: its cameras must be real too (v4l2, or video to replay)");
  if (!rig.cameras.simulated() && rig.actuators.simulated())
    throw ConfigError(file, rig.actuators.line, "actuators",
                      "real cameras drive a real (or emulated) board, not the simulator");
  if (rig.cameras.simulated() && !rig.actuators.simulated() && !rig.actuators.drives_simulation())
    throw ConfigError(file, rig.actuators.line, "actuators.type",
                      "a scenario run drives the simulated head: the " + rig.actuators.type +
                          " emulator cannot stand in for its drives");
  if (!rig.cameras.simulated() && tracker_needs_truth(s.tracker))
    throw ConfigError(s.file.string(), s.tracker.line, "tracker",
                      "real cameras have no ground truth: use a tracker that looks at the images");
  if (!rig.cameras.simulated() &&
      (rig.cameras.sources.size() > s.head.cameras.size() || rig.cameras.sources.size() <= s.head.dominant_index()))
    throw ConfigError(file, rig.cameras.line, "cameras",
                      "head " + s.head.name + " has " + std::to_string(s.head.cameras.size()) +
                          " camera(s), listed in its order; the dominant one, " + s.head.dominant().name +
                          ", needs a source");
  if (rig.actuators.simulated()) return;
  for (const auto& c : rig.actuators.joints)
    if (!s.head.joint(c.joint))
      throw ConfigError(file, c.line, "actuators.joints." + c.joint,
                        "head " + s.head.name + " has no such joint (" + s.head.joint_choices() + ")");
  // What the controller will command must have a channel.
  const std::vector<JointName> needed = controller_joints(s.controller, s.head);
  for (const auto& j : needed) {
    bool mapped = false;
    for (const auto& c : rig.actuators.joints) mapped = mapped || c.joint == j;
    if (!mapped)
      throw ConfigError(file, rig.actuators.joints_line, "actuators.joints",
                        "the " + s.controller.type + " controller needs joint " + j + ", which the rig does not map");
  }
}

RunFolder::RunFolder(const Scenario& scenario, const Rig& rig, const std::filesystem::path& out)
    : scenario_(scenario), rig_(rig), out_(out), partial_(out.string() + ".partial") {
  check_rig(scenario, rig);
  // It must be new, or an empty folder reserved for it (gazelab run's default name); the complete OUT.partial is
  // renamed over it.
  if (fs::exists(out) && !(fs::is_directory(out) && fs::is_empty(out)))
    throw std::invalid_argument("run folder already exists: " + out.string());
  std::error_code ec;
  fs::remove_all(partial_, ec);
  create_output_dir(partial_, "--out", out);
  try {
    // The run folder holds what ran: the scenario, and beside it the rig it ran on (both reload as they are).
    // When the run folder lies in the working tree its files came from, the scenario names them relative to that
    // tree, the rig included (so it reruns in any clone); elsewhere it names the head absolutely and the rig as the
    // copy beside it (a rig portable_path cannot make relative).
    Scenario as_run = scenario;
    const PortablePaths portable(out);
    if (fs::path(portable_path(scenario.rig)).is_absolute()) as_run.rig = "rig.yaml";
    write_text_file(partial_ / "scenario.yaml", to_yaml(as_run));
    write_text_file(partial_ / "rig.yaml", to_yaml(rig));
    write_text_file(partial_ / "head.json",
                    head_json(scenario.head, scenario.cameras.width, scenario.cameras.height, scenario.cameras.fps));
  } catch (...) {
    fs::remove_all(partial_, ec);
    throw;
  }
}

RunFolder::~RunFolder() {
  if (completed_) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
}

void RunFolder::complete(const RunSummary& summary, const RunOptions& options) {
  const Scenario& scenario = scenario_;
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["head"] = scenario.head.name;
  j["gazelab_version"] = version();
  j["git_commit"] = git_commit();
  j["sim_seconds"] = summary.sim_seconds;
  j["wall_seconds"] = summary.wall_seconds;
  j["frames"] = summary.frames;
  j["real_time_factor"] = summary.real_time_factor;
  j["setup_seconds"] = summary.setup_seconds;
  j["loop_real_time_factor"] = summary.loop_real_time_factor;
  j["physics_steps"] = summary.physics_steps;
  j["rendered_images"] = summary.rendered_images;
  for (const auto& [stage, seconds] : summary.stage_seconds) j["stage_seconds"][stage] = seconds;
  for (const auto& [stage, seconds] : summary.stage_p95_seconds) j["stage_p95_seconds"][stage] = seconds;
  j["seed"] = scenario.seed;
  j["cameras"] = {
      {"width", scenario.cameras.width}, {"height", scenario.cameras.height}, {"fps", scenario.cameras.fps}};
  j["renderer"] = summary.renderer;
  j["rig"] = rig_.file.string();
  j["actuators"] = rig_.actuators.type + (rig_.actuators.emulated() ? " (emulated)" : "");
  if (!summary.note.empty()) j["note"] = summary.note;
  if (!summary.sensing.empty()) j["sensing"] = nlohmann::ordered_json::parse(summary.sensing);
  if (summary.line) j["line"] = line_json(*summary.line, summary.note);
  write_text_file(partial_ / "summary.json", j.dump(2) + "\n");
  // The data are complete here; a failed report must not cost them, so it is reported after the rename.
  std::string report_error;
  if (options.report) {
    if (options.progress)
      std::fprintf(stderr, "report: %s in %s ...\n",
                   options.metrics_only ? "metrics.json" : "metrics.json, the pictures and report.html", out_.c_str());
    try {
      build_report(data_dir() / "scripts/report/report.py", {partial_}, std::nullopt, options.metrics_only);
    } catch (const std::exception& e) {
      report_error = e.what();
    }
  }
  fs::rename(partial_, out_);
  completed_ = true;
  if (stopped_early(summary.note))
    throw std::runtime_error("the run stopped early (" + summary.note.substr(stopped_prefix.size()) +
                             "); what it recorded is in " + out_.string());
  if (!report_error.empty())
    throw std::runtime_error("the run folder " + out_.string() + " is complete, but " + report_error);
}

ScenarioAndRig load_for_run(const std::string& file, const std::vector<std::string>& sets, const std::string& rig,
                            long long seed) {
  std::vector<std::string> all = sets;
  if (seed >= 0) all.push_back("seed=" + std::to_string(seed));
  ScenarioAndRig l{load_scenario(file, all), {}};
  if (!rig.empty()) l.scenario.rig = fs::absolute(rig);
  l.rig = load_rig(l.scenario.rig);
  check_rig(l.scenario, l.rig);
  return l;
}

RunSummary run_scenario(const Scenario& scenario, const Rig& rig, const RunOptions& options) {
  RunFolder folder(scenario, rig, options.out_dir);
  RunSummary summary = run_in(scenario, rig, folder.partial(), options);
  folder.complete(summary, options);
  return summary;
}

}  // namespace gazelab
