// gazelab: run, check, replay, report and hw from the command line.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "gazelab/batch/suite.hpp"
#include "gazelab/batch/sweep.hpp"
#include "gazelab/core/error.hpp"
#include "gazelab/core/version.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/report/report_builder.hpp"
#include "gazelab/scenario/catalogue.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/scenario/reference.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/scenario/scenario.hpp"
#include "gazelab/tools/hardware_tools.hpp"
#include "gazelab/tools/replay.hpp"
#ifdef GAZELAB_VIEW
#include "gazelab/view/viewer.hpp"
#endif

namespace fs = std::filesystem;
using namespace gazelab;

namespace {

constexpr int kBadInput = 2;

std::atomic<bool> interrupted{false};

// --seed: a whole number from 0 to 2^63 - 1, said in those words (CLI11's range check prints DBL_MAX in full).
const CLI::Validator kSeed(
    [](std::string& v) -> std::string {
      const bool digits = !v.empty() && v.size() <= 19 && v.find_first_not_of("0123456789") == std::string::npos;
      if (digits && (v.size() < 19 || v <= "9223372036854775807")) return "";
      return "expected a whole number from 0 to 9223372036854775807, got '" + v + "'";
    },
    "SEED");
extern "C" void on_interrupt(int) { interrupted = true; }

// The default run folder, runs/NAME-DATE-TIME (-2, -3, ... when taken), reserved by creating it empty: the
// creation is atomic, so two runs started in the same second never share a folder (nor its NAME.partial). The
// run renames its complete NAME.partial over the empty reservation.
std::string default_run_dir(const std::string& name) {
  return create_fresh_dir(fs::path("runs") / (name + "-" + time_stamp())).string();
}

// A reserved run folder that no run filled (the run failed before its loop): removed again.
void release(const std::string& reserved) {
  std::error_code ec;
  if (!reserved.empty() && fs::is_directory(reserved, ec) && fs::is_empty(reserved, ec)) fs::remove(reserved, ec);
}

struct Inputs {
  std::string scenario;
  std::string rig;
  std::vector<std::string> sets;
  long long seed = -1;
};

// Loads the scenario and its rig, with --seed and --rig applied.
std::pair<Scenario, Rig> load(const Inputs& in) {
  ScenarioAndRig l = load_for_run(in.scenario, in.sets, in.rig, in.seed);
  return {std::move(l.scenario), std::move(l.rig)};
}

// Prints one row per tracker and writes them to RUN_DIR/replay.json.
int replay_main(const std::string& run_dir, const std::vector<std::string>& trackers) {
  const auto results = replay(run_dir, trackers, &std::cerr);
  std::printf("%-11s %7s %7s %7s %7s %7s %7s %6s %8s\n", "tracker", "mean", "median", "p95", "prec@2", "prec@5",
              "prec@10", "lost", "ms/frame");
  nlohmann::ordered_json j = nlohmann::json::array();
  for (const auto& r : results) {
    const auto& s = r.score;
    std::printf("%-11s %7.2f %7.2f %7.2f %7.3f %7.3f %7.3f %6zu %8.3f\n", r.tracker.c_str(), s.mean, s.median, s.p95,
                s.precision_2, s.precision_5, s.precision_10, s.lost, r.ms_per_frame);
    j.push_back({{"tracker", r.tracker},
                 {"frames", s.frames},
                 {"centre_error_px", {{"mean", s.mean}, {"median", s.median}, {"p95", s.p95}}},
                 {"precision", {{"2px", s.precision_2}, {"5px", s.precision_5}, {"10px", s.precision_10}}},
                 {"lost_frames", s.lost},
                 {"ms_per_frame", r.ms_per_frame}});
  }
  const fs::path out = fs::path(run_dir) / "replay.json";
  const fs::path tmp = out.string() + ".partial";
  {
    std::ofstream f(tmp);
    f << j.dump(2) << "\n";
    if (!f.flush()) throw std::runtime_error("writing " + tmp.string() + " failed");
  }
  fs::rename(tmp, out);
  std::printf("scores: %s\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gazelab: a headless testbed for active vision on robot heads"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", std::string("gazelab ") + version() + " (" + git_commit() + ")",
                       "print the version and the git commit it was built from, and exit");
  app.footer("gazelab help COMMAND, or gazelab COMMAND --help, tells more of one command.");

  Inputs in;
  std::string out;
  std::string reserved;  // the default run folder, created empty before the run
  auto add_inputs = [&](CLI::App* cmd) {
    cmd->add_option("scenario", in.scenario, "scenario YAML file")->required();
    cmd->add_option("--rig", in.rig, "rig file (default: the scenario's rig, else rigs/sim.yaml)");
    cmd->add_option("--set", in.sets, "override a scenario key: key.path=value (repeatable)");
    cmd->add_option("--seed", in.seed, "random seed (overrides the scenario's)")->check(kSeed);
  };
  CLI::App* run = app.add_subcommand("run", "run a scenario headless and write a run folder");
  add_inputs(run);
  run->add_option("--out", out, "run folder to create (default: runs/NAME-DATE-TIME)");
  bool no_report = false;
  run->add_flag("--no-report", no_report, "skip metrics.json, the pictures and report.html");
  CLI::App* view = app.add_subcommand(
      "view", "watch a scenario run in a window (the run folder is run's), or play a finished run folder");
  view->add_option("scenario", in.scenario, "scenario YAML file, or a run folder to play")->required();
  view->add_option("--rig", in.rig, "rig file (default: the scenario's rig, else rigs/sim.yaml)");
  view->add_option("--set", in.sets, "override a scenario key: key.path=value (repeatable)");
  view->add_option("--seed", in.seed, "random seed (overrides the scenario's)")->check(kSeed);
  view->add_option("--out", out, "run folder to create (default: runs/NAME-DATE-TIME)");
  view->add_flag("--no-report", no_report, "skip metrics.json, the pictures and report.html");
  long view_frames = -1;
  std::string screenshot;
  view->add_option("--frames", view_frames,
                   "show this many frames (or up to the run's end) as fast as they come, then exit")
      ->check(CLI::Range(0L, 100000000L));
  view->add_option("--screenshot", screenshot,
                   "save the window's last picture here (PNG) as it closes (with --frames: after that many)");
  bool view_maps = false;
  view->add_flag("--maps", view_maps,
                 "start with the tracker's inner pictures (saliency maps) in place of the "
                 "camera images; key m toggles them");
  CLI::App* check = app.add_subcommand("check", "validate a scenario and its rig without running");
  add_inputs(check);
  std::string run_dir;
  std::vector<std::string> replay_trackers;
  CLI::App* replay_cmd = app.add_subcommand(
      "replay", "run trackers over a run's recorded left-eye frames and score them on its ground truth");
  replay_cmd->add_option("run_dir", run_dir, "run folder recorded with record.frames: true")->required();
  replay_cmd->add_option("--tracker", replay_trackers, "democratic, truth, csrt, kcf or mil (repeatable)")->required();
  std::vector<std::string> report_runs;
  std::string report_out;
  CLI::App* hw = app.add_subcommand("hw", "talk to a rig's servo board");
  hw->require_subcommand(1);
  std::string hw_rig, hw_joint;
  double hw_deg = 0.0;
  CLI::App* probe = hw->add_subcommand("probe", "check that the port opens and the board answers; moves nothing");
  probe->add_option("--rig", hw_rig, "rig file")->required();
  CLI::App* jog = hw->add_subcommand("jog", "move one joint through the safety layer");
  jog->add_option("--rig", hw_rig, "rig file")->required();
  jog->add_option("--joint", hw_joint, "joint name")->required();
  jog->add_option("--deg", hw_deg, "target angle in degrees")->required();
  std::string hw_head;
  for (CLI::App* c : {probe, jog}) c->add_option("--head", hw_head, "head name or folder (default: the rig's head)");
  CLI::App* report_cmd = app.add_subcommand(
      "report", "rebuild a run's report, or overlay several runs (gain A against gain B) into --out");
  report_cmd->add_option("runs", report_runs, "run folders")->required();
  report_cmd->add_option("--out", report_out, "folder for a comparison of several runs");

  SuiteOptions suite;
  CLI::App* test = app.add_subcommand(
      "test", "run scenarios and check their expect: conditions: a table, exit 0 only if all hold, JUnit XML");
  test->add_option("scenarios", suite.inputs, "scenario files, or folders of them")->required();
  test->add_option("--junit", suite.junit, "write JUnit XML here (one testcase per scenario)");
  test->add_option("-j,--jobs", suite.jobs, "scenarios run side by side (default 1)")->check(CLI::Range(1, 256));
  test->add_option("--timeout", suite.timeout_s, "seconds (wall clock) a scenario may run before it is stopped")
      ->check(CLI::PositiveNumber);
  test->add_option("--out", suite.out, "folder for the run folders (default: runs/test-DATE-TIME)");
  test->add_flag("--keep", suite.keep, "keep the run folders of passing scenarios too (failures' are always kept)");
  test->add_option("--rig", suite.rig, "rig file for every scenario (default: each scenario's)");
  test->add_option("--set", suite.sets, "override a key of every scenario: key.path=value (repeatable)");
  test->add_option("--seed", suite.seed, "random seed for every scenario")->check(kSeed);

  std::string sweep_file;
  SweepOptions sweep_opts;
  bool collect = false;
  int point = -1;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "run a scenario over a sweep file's axes (local processes or a Slurm job array) into sweep.csv");
  sweep->add_option("sweep", sweep_file, "sweep file (sweeps/*.yaml)")->required();
  sweep->add_option("--out", sweep_opts.out, "sweep folder (default: runs/NAME); a sweep run again resumes");
  sweep->add_option("-j,--jobs", sweep_opts.jobs, "points run side by side (default 1)")->check(CLI::Range(1, 256));
  CLI::Option* slurm = sweep->add_flag("--slurm", sweep_opts.slurm,
                                       "submit one Slurm job array (a task per point) and a job that aggregates");
  sweep->add_option("--partition", sweep_opts.partition, "Slurm partition (with --slurm)")->needs(slurm);
  sweep->add_option("--time", sweep_opts.time, "Slurm time limit per task, e.g. 00:30:00 (with --slurm)")->needs(slurm);
  CLI::Option* collect_opt =
      sweep->add_flag("--collect", collect, "aggregate the points finished so far into sweep.csv and the report");
  sweep->add_option("--point", point, "run the point with this index in this process (what each task does)")
      ->check(CLI::Range(0, 100000000))
      ->excludes(collect_opt)
      ->excludes(slurm);
  collect_opt->excludes(slurm);
  bool dry_run = false;
  sweep->add_flag("--dry-run", dry_run, "check the sweep and list its points; run and write nothing")
      ->excludes(collect_opt)
      ->excludes(slurm);

  CLI::App* list = app.add_subcommand("list",
                                      "what there is to run and to build with: heads, scenarios, a head's joints, "
                                      "and the registered trackers, controllers, stimuli, actuator models, "
                                      "backends and camera sources with their options and defaults");
  std::string list_what, list_head;
  std::string list_kinds = "heads, scenarios, joints";
  for (const auto& k : component_kinds()) list_kinds += ", " + k;
  list->add_option("what", list_what, "one of " + list_kinds + " (default: every registered component)");
  list->add_option("--head", list_head, "with joints: the head (a name, a folder or a head.yaml)");
  CLI::App* schema_cmd = app.add_subcommand(
      "schema", "every key of the scenario format and of each component: type, default, unit and meaning");
  std::string schema_what;
  bool schema_markdown = false;
  schema_cmd->add_option("component", schema_what, "scenario, or a component's name (default: all of them)");
  schema_cmd->add_flag("--markdown", schema_markdown, "as Markdown (docs/scenario-reference.md is this)");
  CLI::App* init = app.add_subcommand("init", "write a commented starting scenario for a head");
  std::string init_file, init_head;
  init->add_option("scenario", init_file, "the scenario file to write (must not exist)")->required();
  init->add_option("--head", init_head, "the head (gazelab list heads)")->required();
  CLI::App* help = app.add_subcommand("help", "the commands, or one command's options");
  std::string help_on;
  help->add_option("command", help_on, "a command");

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kBadInput;
  }

  try {
    if (help->parsed() || app.get_subcommands().empty()) {
      if (help_on.empty()) {
        // Not app.help(): that would print the help subcommand's own.
        std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
        return help->parsed() ? 0 : kBadInput;
      }
      for (const CLI::App* c : app.get_subcommands({}))
        if (c->get_name() == help_on && c != help) {
          std::cout << c->help();
          return 0;
        }
      std::string known;
      for (const CLI::App* c : app.get_subcommands({}))
        if (c != help) known += (known.empty() ? "" : ", ") + c->get_name();
      throw ConfigError("help", 0, "", "no command '" + help_on + "' (the commands: " + known + ")");
    }
    if (init->parsed()) {
      std::error_code ec;
      if (fs::exists(init_file, ec) || ec)
        throw ConfigError(init_file, 0, "", "already exists: init writes a new file");
      const std::string text = starting_scenario(init_head, init_file);
      const fs::path tmp = init_file + ".partial";
      {
        std::ofstream f(tmp);
        f << text;
        if (!f.flush()) throw ConfigError(init_file, 0, "", "cannot write it");
      }
      fs::rename(tmp, init_file, ec);
      if (ec) throw ConfigError(init_file, 0, "", "cannot write it: " + ec.message());
      std::cout << init_file << ": a starting scenario for head " << init_head << "; gazelab check " << init_file
                << " validates it\n";
      return 0;
    }
    if (schema_cmd->parsed()) {
      try {
        std::cout << schema_reference(schema_what, schema_markdown);
      } catch (const std::invalid_argument& e) {
        throw ConfigError("schema", 0, "", e.what());
      }
      return 0;
    }
    if (list->parsed()) {
      const fs::path here = fs::current_path();
      if (!list_head.empty() && list_what != "joints")
        throw ConfigError("list", 0, "--head", "goes with `list joints`");
      if (list_what == "heads") {
        std::cout << describe_heads(here);
      } else if (list_what == "scenarios") {
        std::cout << describe_scenarios(here);
      } else if (list_what == "joints") {
        if (list_head.empty()) throw ConfigError("list joints", 0, "--head", "which head? (gazelab list heads)");
        std::cout << describe_joints(list_head, here);
      } else {
        if (!list_what.empty() &&
            std::find(component_kinds().begin(), component_kinds().end(), list_what) == component_kinds().end())
          throw ConfigError("list", 0, "",
                            "nothing called '" + list_what + "' to list (the choices: " + list_kinds + ")");
        std::cout << describe_components(list_what);
      }
      return 0;
    }
    if (replay_cmd->parsed()) return replay_main(run_dir, replay_trackers);
    if (test->parsed()) return run_suite(suite, std::cout, &interrupted);
    if (sweep->parsed()) {
      // A task (--point) or an aggregation (--collect) works on a sweep checked when it was planned.
      const Sweep plan = load_sweep(sweep_file, point < 0 && !collect);
      if (dry_run) {
        std::cout << sweep_file << ": ok (" << plan.name << ", " << plan.points.size() << " points of "
                  << plan.scenario.string() << ")\n";
        for (const auto& p : plan.points) {
          std::cout << "  " << p.name;
          // Its axis values, then the keys that follow them.
          const auto sets = plan.overrides(p);
          for (size_t i = plan.sets.size(); i < sets.size(); ++i) std::cout << "  " << sets[i];
          std::cout << "\n";
        }
        return 0;
      }
      const fs::path dir = sweep_dir(plan, sweep_opts);
      if (collect) return collect_sweep(dir) == 0 ? 0 : 1;
      if (point >= 0) return run_sweep_point(plan, dir, point, &interrupted);
      return run_sweep(plan, sweep_opts, std::cout, &interrupted);
    }
    if (hw->parsed()) {
      const Rig rig = load_rig(hw_rig);
      if (hw_head.empty()) hw_head = rig.head;
      if (hw_head.empty()) throw ConfigError(rig.file.string(), 0, "head", "the rig names no head: give --head");
      const fs::path urdf = load_head(hw_head, rig.file).urdf;
      if (probe->parsed()) {
        probe_rig(rig, urdf, std::cout);
      } else {
        if (!jog_joint(rig, urdf, hw_joint, hw_deg, std::cout, &interrupted)) return interrupted ? 130 : 1;
      }
      return 0;
    }
    if (report_cmd->parsed()) {
      if (report_runs.size() > 1 && report_out.empty())
        throw ConfigError("--out", 0, "", "needed to compare several runs");
      for (const auto& r : report_runs)
        for (const char* needed : {"scenario.yaml", "log.csv"})
          if (!fs::is_regular_file(fs::path(r) / needed))
            throw ConfigError(r, 0, "", std::string("not a run folder: ") + needed + " is missing");
      std::vector<fs::path> paths(report_runs.begin(), report_runs.end());
      for (const auto& w : build_report(data_dir() / "scripts/report/report.py", paths,
                                        report_out.empty() ? std::nullopt : std::optional<fs::path>(report_out)))
        std::cerr << "warning: " << w << "\n";
      std::cout << "report: " << (fs::path(report_out.empty() ? report_runs[0] : report_out) / "report.html").string()
                << "\n";
      return 0;
    }
    if (view->parsed()) {
#ifdef GAZELAB_VIEW
      ViewOptions vo{.out_dir = {},
                     .next_out_dir = {},
                     .report = !no_report,
                     .frames = view_frames,
                     .screenshot = screenshot,
                     .maps = view_maps,
                     .interrupt = &interrupted};
      if (fs::is_directory(in.scenario)) {
        if (!in.rig.empty() || !in.sets.empty() || in.seed >= 0 || !out.empty())
          throw ConfigError(in.scenario, 0, "",
                            "a run folder plays as it was recorded: no --rig, --set, --seed or --out");
        return view_run(in.scenario, vo);
      }
      auto [scenario, rig] = load(in);
      if (!out.empty() && fs::exists(out)) throw ConfigError(out, 0, "--out", "run folder already exists");
      if (out.empty()) reserved = out = default_run_dir(scenario.name);
      vo.out_dir = out;
      vo.next_out_dir = [&] { return create_fresh_dir(out); };
      return view_scenario(scenario, rig, vo);
#else
      throw ConfigError("view", 0, "",
                        "this gazelab was built without its viewer (it needs libglfw3-dev, libgl-dev "
                        "and libcsv-dev when it is configured)");
#endif
    }
    auto [scenario, rig] = load(in);
    if (check->parsed()) {
      std::cout << in.scenario << ": ok (" << scenario.name << ", head " << scenario.head.name << ", "
                << scenario.duration << " s, " << scenario.cameras.width << "x" << scenario.cameras.height << " at "
                << scenario.cameras.fps << " Hz, rig " << rig.file.string() << ")\n";
      for (const auto& note :
           controller_notes(scenario.controller, scenario.head, scenario.latency, 1.0 / scenario.cameras.fps))
        std::cout << "  " << note << "\n";
      return 0;
    }
    if (!out.empty() && fs::exists(out)) throw ConfigError(out, 0, "--out", "run folder already exists");
    if (out.empty()) reserved = out = default_run_dir(scenario.name);
    const RunSummary summary = run_scenario(
        scenario, rig, {.out_dir = out, .progress = true, .report = !no_report, .interrupt = &interrupted});
    std::fprintf(stderr, "%ld frames, %.2f s simulated in %.2f s (%.1fx real time)\n", summary.frames,
                 summary.sim_seconds, summary.wall_seconds, summary.real_time_factor);
    std::cout << "run folder: " << out << "\n";
    if (summary.note == "interrupted") {
      std::cerr << "interrupted: the head was sent its rest pose; the run folder holds what ran\n";
      return 130;
    }
    return 0;
  } catch (const ConfigError& e) {
    release(reserved);
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
#ifdef GAZELAB_VIEW
  } catch (const NoDisplay& e) {
    release(reserved);
    std::cerr << "gazelab view: " << e.what() << "\n";
    return kBadInput;
#endif
  } catch (const std::exception& e) {
    release(reserved);
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
