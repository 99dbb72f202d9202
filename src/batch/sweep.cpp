#include "gazelab/batch/sweep.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "gazelab/core/error.hpp"
#include "gazelab/core/process.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/report/report_builder.hpp"
#include "gazelab/scenario/expectations.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/scenario/scenario.hpp"
#include "gazelab/scenario/yaml_reader.hpp"

namespace gazelab {
namespace {

namespace fs = std::filesystem;
using detail::YamlReader;
using json = nlohmann::ordered_json;

// A YAML value as the text --set takes (flow style: a list stays one line).
std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

// The values of one axis: a list, or a range {from, to, steps} (steps values, ends included) or {from, to, step}.
std::vector<std::string> axis_values(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  std::vector<std::string> out;
  if (n.IsSequence()) {
    if (n.size() == 0) r.fail(n, key, "an axis needs at least one value");
    for (const auto& v : n) out.push_back(yaml_text(v));
    return out;
  }
  if (!n.IsMap()) r.fail(n, key, "expected a list of values or a range {from, to, steps} or {from, to, step}");
  r.allow(n, key, {"from", "to", "steps", "step"});
  if (!n["from"] || !n["to"] || (!n["steps"] == !n["step"]))
    r.fail(n, key, "a range needs from, to and one of steps or step");
  const double from = r.checked(n["from"], key + ".from");
  const double to = r.checked(n["to"], key + ".to");
  std::vector<double> values;
  if (n["steps"]) {
    const double steps = r.checked(n["steps"], key + ".steps", 1.0, 10000.0);
    if (steps != std::floor(steps)) r.fail(n["steps"], key + ".steps", "expected a whole number");
    for (int i = 0; i < static_cast<int>(steps); ++i)
      values.push_back(steps == 1 ? from : from + (to - from) * i / (steps - 1));
  } else {
    const double step = r.checked(n["step"], key + ".step", 0.0, std::nullopt, true);
    const double count = std::floor(std::abs(to - from) / step + 1e-9) + 1;
    if (count > 10000) r.fail(n["step"], key + ".step", "more than 10000 values");
    for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(from + (to >= from ? step : -step) * i);
  }
  for (double v : values) out.push_back(number_text(v));
  return out;
}

// A value for points.json: a number, a boolean or a string, as YAML reads it.
json typed(const std::string& text) {
  const YAML::Node n = YAML::Load(text);
  if (n.IsScalar()) {
    long long i = 0;
    double d = 0.0;
    bool b = false;
    if (YAML::convert<long long>::decode(n, i)) return i;
    if (YAML::convert<double>::decode(n, d)) return d;
    if (YAML::convert<bool>::decode(n, b)) return b;
    return n.Scalar();
  }
  return text;
}

// FNV-1a of the base scenario's text: a plan is tied to the scenario as it was when the plan was written.
std::string text_hash(const fs::path& file) {
  std::ifstream f(file, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  for (char c; f.get(c);) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// A scenario key at or inside another: the key itself, one of its fields, or one of its elements.
bool within(const std::string& inner, const std::string& outer) {
  return inner == outer || inner.starts_with(outer + ".") || inner.starts_with(outer + "[");
}

std::string value_of(const SweepPoint& p, const std::string& axis) {
  for (const auto& [k, v] : p.values)
    if (k == axis) return v;
  return "";
}

json plan(const Sweep& s) {
  json points = json::array();
  for (const auto& p : s.points) {
    json values = json::object();
    for (const auto& [k, v] : p.values) values[k] = typed(v);
    points.push_back({{"index", p.index}, {"name", p.name}, {"values", values}, {"sets", s.overrides(p)}});
  }
  return {{"sweep", s.name},
          {"file", fs::absolute(s.file).string()},
          {"scenario", fs::absolute(s.scenario).string()},
          {"scenario_fnv1a", text_hash(s.scenario)},
          {"axes", s.axes},
          {"follow", json(std::map<std::string, std::string>(s.follows.begin(), s.follows.end()))},
          {"figures", s.figures},
          {"points", points}};
}

fs::path point_dir(const fs::path& out, const SweepPoint& p) { return out / "points" / p.name; }
bool complete(const fs::path& out, const SweepPoint& p) {
  return fs::is_regular_file(point_dir(out, p) / "metrics.json");
}

void write_file(const fs::path& file, const std::string& text, bool executable = false) {
  const fs::path tmp = file.string() + ".partial";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f.flush()) throw std::runtime_error("writing " + tmp.string() + " failed");
  }
  if (executable)
    fs::permissions(tmp, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                             fs::perms::others_exec);
  fs::rename(tmp, file);
}

// Whether OUT's plan is this sweep's: its base scenario (path and text) and every point's overrides. Throws
// ConfigError when OUT holds another plan; false when it holds none.
bool same_plan(const Sweep& s, const fs::path& out, const std::string& remedy) {
  const fs::path file = out / "points.json";
  if (!fs::is_regular_file(file)) return false;
  json have;
  try {
    std::ifstream f(file);
    have = json::parse(f);
  } catch (const json::parse_error&) {
    throw ConfigError(file.string(), 0, "", "not a sweep plan (malformed JSON): " + remedy);
  }
  const json want = plan(s);
  for (const char* key : {"scenario", "scenario_fnv1a", "points"})
    if (!have.contains(key) || have[key] != want[key])
      throw ConfigError(out.string(), 0, "--out",
                        "holds another sweep's points (its points.json differs in '" + std::string(key) +
                            "': the sweep file or its scenario changed): " + remedy);
  return true;
}

// Creates the sweep folder with its plan, or checks that the folder holds this very sweep (to resume it).
void prepare(const Sweep& s, const fs::path& out) {
  create_output_dir(out / "points", "--out", out);
  if (!same_plan(s, out, "use another --out, or remove the folder to start again"))
    write_file(out / "points.json", plan(s).dump(2) + "\n");
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string sbatch(std::vector<std::string> args) {
  args.insert(args.begin(), {"sbatch", "--parsable"});
  std::string output;
  int status = 0;
  try {
    ProcessSpec spec;
    spec.argv = args;
    status = run_process(spec, &output);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("sbatch not found: is Slurm installed? (without --slurm the sweep runs locally)");
  }
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  if (status != 0) throw std::runtime_error("sbatch failed: " + output);
  // --parsable prints "ID" or "ID;CLUSTER" on its last line (warnings, if any, come before).
  std::string id = output.substr(output.rfind('\n') == std::string::npos ? 0 : output.rfind('\n') + 1);
  id = id.substr(0, id.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch gave no job id: " + output);
  return id;
}

int submit(const Sweep& s, const SweepOptions& o, const fs::path& out, const std::vector<int>& pending,
           std::ostream& os) {
  const fs::path dir = fs::absolute(out);
  const fs::path slurm = dir / "slurm";
  fs::create_directories(slurm);
  const std::string self = shell_quote(self_executable().string());
  const std::string sweep = shell_quote(fs::absolute(s.file).string());
  // A task's point is its array's first index (the script's argument) plus SLURM_ARRAY_TASK_ID: Slurm caps array
  // indices (MaxArraySize, 1001 by default), so a large sweep goes as several arrays of at most 1000 tasks.
  write_file(slurm / "task.sh",
             "#!/bin/sh\n# One sweep point per array task: point = $1 + SLURM_ARRAY_TASK_ID.\n"
             "export LP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-1}\"\n"
             "exec " +
                 self + " sweep " + sweep + " --out " + shell_quote(dir.string()) +
                 " --point \"$(( $1 + SLURM_ARRAY_TASK_ID ))\"\n",
             true);
  write_file(slurm / "collect.sh",
             "#!/bin/sh\n# After the arrays: sweep.csv and the sweep report from whatever finished.\n"
             "exec " +
                 self + " sweep " + sweep + " --out " + shell_quote(dir.string()) + " --collect\n",
             true);
  std::vector<std::string> common{"--job-name=gazelab-" + s.name};
  if (!o.partition.empty()) common.push_back("--partition=" + o.partition);
  if (!o.time.empty()) common.push_back("--time=" + o.time);
  constexpr int kChunk = 1000;
  std::vector<std::string> arrays;
  for (size_t k = 0; k < pending.size();) {
    const int base = pending[k] / kChunk * kChunk;
    // This chunk's indices, relative to base, runs of consecutive ones as ranges (0-5,7,9-12).
    std::string indices;
    while (k < pending.size() && pending[k] < base + kChunk) {
      size_t e = k;
      while (e + 1 < pending.size() && pending[e + 1] == pending[e] + 1 && pending[e + 1] < base + kChunk) ++e;
      if (!indices.empty()) indices += ',';
      indices += std::to_string(pending[k] - base);
      if (e > k) indices.append("-").append(std::to_string(pending[e] - base));
      k = e + 1;
    }
    std::vector<std::string> array = common;
    array.insert(array.end(), {"--array=" + indices, "--cpus-per-task=1", "--output=" + (slurm / "%A_%a.out").string(),
                               (slurm / "task.sh").string(), std::to_string(base)});
    arrays.push_back(sbatch(array));
  }
  std::string after;
  for (const auto& id : arrays) after.append(":").append(id);
  std::vector<std::string> collect = common;
  collect.insert(collect.end(), {"--dependency=afterany" + after, "--kill-on-invalid-dep=yes",
                                 "--output=" + (slurm / "collect_%j.out").string(), (slurm / "collect.sh").string()});
  const std::string collect_id = sbatch(collect);
  write_file(slurm / "jobs.json",
             json{{"arrays", arrays}, {"collect", collect_id}, {"points", pending}}.dump(2) + "\n");
  std::string ids;
  for (const auto& id : arrays) ids.append(ids.empty() ? "" : ",").append(id);
  os << "sweep " << s.name << ": submitted job array" << (arrays.size() > 1 ? "s " : " ") << ids << " ("
     << pending.size() << " of " << s.points.size() << " points) and job " << collect_id
     << " to aggregate them after it\n"
     << "  watch: squeue -j " << ids << "," << collect_id << "\n"
     << "  results: " << (dir / "sweep.csv").string() << " and " << (dir / "sweep.html").string()
     << " once both are done; gazelab sweep " << s.file.string() << " --out " << out.string()
     << " --collect aggregates what has finished\n";
  return 0;
}

}  // namespace

std::vector<std::string> Sweep::overrides(const SweepPoint& p) const {
  std::vector<std::string> o = sets;
  for (const auto& [k, v] : p.values) o.push_back(k + "=" + v);
  for (const auto& [key, axis] : follows) o.push_back(key + "=" + value_of(p, axis));
  return o;
}

Sweep load_sweep(const fs::path& file, bool every_point) {
  const YamlReader r(file);
  const YAML::Node root = r.load();
  r.allow(root, "", {"name", "scenario", "set", "axes", "follow", "seeds", "figures"});
  Sweep s;
  s.file = file;
  s.name = r.text(root, "", "name", file.stem().string());
  if (!root["scenario"]) r.fail(root, "scenario", "a sweep needs scenario: the base scenario file");
  const fs::path scen = r.scalar<std::string>(root["scenario"], "scenario", "a scenario file");
  // Beside the sweep file first, then in its working tree, then in the installed data.
  s.scenario = resolve_data_path(scen, file);
  if (!detail::is_file(s.scenario)) r.fail(root["scenario"], "scenario", "not found: " + s.scenario.string());
  std::vector<std::pair<std::string, YAML::Node>> fixed;
  if (const YAML::Node set = root["set"]) {
    if (!set.IsMap()) r.fail(set, "set", "expected a mapping of scenario key: value");
    for (auto it = set.begin(); it != set.end(); ++it) {
      const std::string key = r.key(it->first, "set");
      s.sets.push_back(key + "=" + yaml_text(it->second));
      fixed.emplace_back("set." + key, it->second);
    }
  }
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  std::vector<YAML::Node> axis_nodes;
  // A key an axis or a follow: sets may lie inside a set: key (it refines it), not at or above one (it would replace
  // it), nor overlap an axis so far (the same key, one inside the other).
  auto refuse_overlaps = [&](const YAML::Node& n, const std::string& where, const std::string& key) {
    for (const auto& [k, v] : axes)
      if (within(key, k) || within(k, key)) r.fail(n, where, k == key ? "also an axis" : "overlaps the axis " + k);
    for (const auto& set : s.sets)
      if (const std::string k = set.substr(0, set.find('=')); within(k, key))
        r.fail(n, where, k == key ? "also set under set:" : "would replace " + k + " under set:");
  };
  if (const YAML::Node a = root["axes"]) {
    if (!a.IsMap()) r.fail(a, "axes", "expected a mapping of scenario key: values");
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string key = r.key(it->first, "axes");
      if (key == "seed") r.fail(it->first, "axes.seed", "give the seeds as seeds: [...] (or seeds: N)");
      auto values = axis_values(r, it->second, "axes." + key);
      for (size_t i = 0; i < values.size(); ++i)
        for (size_t j = 0; j < i; ++j)
          if (values[i] == values[j] || (typed(values[i]).is_number() && typed(values[i]) == typed(values[j])))
            r.fail(it->second, "axes." + key, "the value " + values[i] + " comes twice: two points would be one");
      refuse_overlaps(it->first, "axes." + key, key);
      axes.emplace_back(key, std::move(values));
      axis_nodes.push_back(it->second);
    }
  }
  if (const YAML::Node seeds = root["seeds"]) {
    for (const auto& set : s.sets)
      if (set.rfind("seed=", 0) == 0) r.fail(seeds, "seeds", "the seed is also set under set:");
    std::vector<std::string> values;
    if (seeds.IsScalar()) {
      const auto n = r.checked(seeds, "seeds", 1.0, 10000.0);
      if (n != std::floor(n)) r.fail(seeds, "seeds", "expected a count of seeds or a list of them");
      for (int i = 1; i <= static_cast<int>(n); ++i) values.push_back(std::to_string(i));
    } else if (seeds.IsSequence() && seeds.size() > 0) {
      for (const auto& v : seeds) {
        const std::string seed = std::to_string(r.scalar<std::uint64_t>(v, "seeds", "a seed"));
        if (std::find(values.begin(), values.end(), seed) != values.end())
          r.fail(v, "seeds", "seed " + seed + " comes twice");
        values.push_back(seed);
      }
    } else {
      r.fail(seeds, "seeds", "expected a count of seeds or a list of them");
    }
    axes.emplace_back("seed", values);
    axis_nodes.push_back(seeds);
  }
  if (axes.empty()) r.fail(root, "axes", "a sweep needs axes (scenario keys with lists or ranges) or seeds");
  // Keys that take an axis's own value at every point instead of making an axis of their own (one quantity set
  // in two places, a camera's speed say). A followed key may not overlap an axis (the same key, one inside the
  // other) or lie above a set: key, which it would replace; inside a set: key it refines it.
  std::vector<YAML::Node> follow_nodes;
  if (const YAML::Node f = root["follow"]) {
    if (!f.IsMap()) r.fail(f, "follow", "expected a mapping of scenario key: the axis whose values it takes");
    for (auto it = f.begin(); it != f.end(); ++it) {
      const std::string key = r.key(it->first, "follow");
      const auto axis = r.scalar<std::string>(it->second, "follow." + key, "an axis of this sweep");
      if (std::none_of(axes.begin(), axes.end(), [&](const auto& a) { return a.first == axis; }))
        r.fail(it->second, "follow." + key, "'" + axis + "' is not an axis of this sweep");
      refuse_overlaps(it->first, "follow." + key, key);
      for (const auto& [k, a] : s.follows)
        if (k == key) r.fail(it->first, "follow." + key, "follows twice");
      s.follows.emplace_back(key, axis);
      follow_nodes.push_back(it->first);
    }
  }
  size_t count = 1;
  for (const auto& [k, v] : axes) {
    count *= v.size();
    if (count > 100000) r.fail(root["axes"], "axes", "more than 100000 points");
    s.axes.push_back(k);
  }
  // The points: the product of the axes, the last axis fastest.
  const size_t width = std::max<size_t>(3, std::to_string(count - 1).size());
  for (size_t i = 0; i < count; ++i) {
    SweepPoint p;
    p.index = static_cast<int>(i);
    const std::string digits = std::to_string(i);
    p.name = "p";
    p.name.append(width - std::min<size_t>(width, digits.size()), '0').append(digits);
    size_t rest = i;
    for (size_t a = axes.size(); a-- > 0;) {
      const auto& values = axes[a].second;
      p.values.insert(p.values.begin(), {axes[a].first, values[rest % values.size()]});
      rest /= values.size();
    }
    s.points.push_back(std::move(p));
  }
  // Every point must load: an error is the sweep file's, at the axis (or followed or fixed key) that caused it.
  HeadSpec head;
  for (const auto& p : s.points) {
    if (!every_point && p.index > 0) break;
    try {
      const Scenario sc = load_scenario(s.scenario, s.overrides(p));
      if (p.index == 0) head = sc.head;
    } catch (const ConfigError& e) {
      std::string key = e.key();
      for (size_t a = 0; a < axes.size(); ++a)
        if (within(key, axes[a].first))
          r.fail(axis_nodes[a], "axes." + axes[a].first,
                 p.name + " (" + axes[a].first + " = " + p.values[a].second + "): " + e.what());
      for (size_t f = 0; f < s.follows.size(); ++f)
        if (const auto& [k, axis] = s.follows[f]; within(key, k))
          r.fail(follow_nodes[f], "follow." + k, p.name + " (" + axis + " = " + value_of(p, axis) + "): " + e.what());
      for (const auto& [k, n] : fixed)
        if (k == "set." + key || key.starts_with(k.substr(4) + ".")) r.fail(n, k, e.what());
      throw ConfigError(file.string(), 0, "scenario", "the base scenario (with " + p.name + "'s values): " + e.what());
    }
  }
  if (const YAML::Node f = root["figures"]) {
    if (!f.IsSequence()) r.fail(f, "figures", "expected a list of figures (metrics.json paths)");
    for (const auto& n : f) {
      const auto name = r.scalar<std::string>(n, "figures", "a figure");
      if (!FigureCatalogue::shipped().provides(name, head))
        r.fail(n, "figures",
               "no metric provides '" + name + "' (the figures: " + FigureCatalogue::shipped().file().string() + ")");
      s.figures.push_back(name);
    }
  }
  return s;
}

fs::path sweep_dir(const Sweep& s, const SweepOptions& o) { return o.out.empty() ? fs::path("runs") / s.name : o.out; }

int run_sweep_point(const Sweep& s, const fs::path& out, int index, const std::atomic<bool>* interrupt) {
  if (index < 0 || index >= static_cast<int>(s.points.size()))
    throw ConfigError("--point", 0, "", "the sweep has points 0 to " + std::to_string(s.points.size() - 1));
  const SweepPoint& p = s.points[index];
  // The task runs the point its plan names: a sweep file or scenario edited since then is refused.
  if (!same_plan(s, out, "run the sweep into another --out"))
    throw ConfigError(out.string(), 0, "--out", "no sweep here (no points.json): run the sweep first");
  // One process per point at a time (a sweep resubmitted while its array still runs, two local sweeps).
  const fs::path lock_file = point_dir(out, p).string() + ".lock";
  const int lock = open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock < 0) throw std::runtime_error("cannot create " + lock_file.string());
  struct Unlock {
    int fd;
    ~Unlock() { close(fd); }
  } unlock{lock};
  if (flock(lock, LOCK_EX | LOCK_NB) != 0) {
    std::fprintf(stderr, "%s: already running in another process\n", p.name.c_str());
    return 0;
  }
  if (complete(out, p)) return 0;
  const fs::path dir = point_dir(out, p);
  fs::remove_all(dir);  // a folder without metrics.json: a run whose report failed, to run again
  Scenario scenario = load_scenario(s.scenario, s.overrides(p));
  const Rig rig = load_rig(scenario.rig);
  RunSummary summary;
  try {
    summary =
        run_scenario(scenario, rig, {.out_dir = dir, .report = true, .metrics_only = true, .interrupt = interrupt});
  } catch (...) {
    // A run that stopped early (its folder complete, its note "stopped: ...") is no point of the sweep.
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
  if (!summary.note.empty()) {
    // Interrupted (or any shorter run): it runs again when the sweep resumes.
    fs::remove_all(dir);
    return summary.note == "interrupted" ? 130 : 1;
  }
  return complete(out, p) ? 0 : 1;
}

int collect_sweep(const fs::path& out) {
  if (!fs::is_regular_file(out / "points.json"))
    throw ConfigError(out.string(), 0, "--out", "no sweep here (no points.json)");
  ProcessSpec spec;
  spec.argv = {report_python(), (data_dir() / "scripts/report/sweep.py").string(), out.string()};
  return run_process(spec);
}

int run_sweep(const Sweep& s, const SweepOptions& o, std::ostream& os, const std::atomic<bool>* interrupt) {
  const fs::path out = sweep_dir(s, o);
  prepare(s, out);
  std::vector<int> pending;
  for (const auto& p : s.points)
    if (!complete(out, p)) pending.push_back(p.index);
  const size_t already = s.points.size() - pending.size();
  if (already > 0)
    os << "sweep " << s.name << ": " << already << " of " << s.points.size() << " points already complete in "
       << out.string() << "\n"
       << std::flush;
  if (o.slurm && !pending.empty()) return submit(s, o, out, pending, os);

  const int jobs = std::max(1, o.jobs);
  std::vector<ProcessSpec> specs;
  for (int i : pending) {
    const fs::path log = point_dir(out, s.points[i]).string() + ".log";
    fs::remove(log);
    specs.push_back({.argv = {self_for_spawn().string(), "sweep", s.file.string(), "--out", out.string(), "--point",
                              std::to_string(i)},
                     .env = renderer_threads_env(jobs),
                     .output = log});
  }
  const bool tty = isatty(fileno(stderr));
  size_t done = 0, running = 0, failed = 0;
  const auto progress = [&] {
    std::fprintf(stderr, "%ssweep %s: %zu done, %zu running, %zu left%s%s", tty ? "\r" : "", s.name.c_str(),
                 already + done, running, pending.size() - done - running,
                 failed ? (", " + std::to_string(failed) + " failed").c_str() : "", tty ? "  " : "\n");
    std::fflush(stderr);
  };
  std::vector<std::string> failures;
  std::vector<bool> began(specs.size(), false);
  run_pool(
      specs, jobs, interrupt,
      [&](size_t k) {
        began[k] = true;
        ++running;
        if (tty) progress();
      },
      [&](size_t k, int status) {
        if (began[k]) --running;
        ++done;
        if (status != 0 && !(interrupt && interrupt->load())) {
          ++failed;
          failures.push_back(s.points[pending[k]].name + " (exit " + std::to_string(status) + ", see " +
                             point_dir(out, s.points[pending[k]]).string() + ".log)");
        }
        progress();
      });
  if (tty && !specs.empty()) std::fprintf(stderr, "\n");
  if (interrupt && interrupt->load()) {
    os << "sweep " << s.name << ": interrupted; run it again to complete the missing points\n";
    return 130;
  }
  for (const auto& f : failures) os << "failed: " << f << "\n";
  os << std::flush;
  const int collected = collect_sweep(out);
  return failures.empty() && collected == 0 ? 0 : 1;
}

}  // namespace gazelab
