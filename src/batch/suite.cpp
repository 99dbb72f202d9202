#include "gazelab/batch/suite.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <ostream>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "gazelab/core/error.hpp"
#include "gazelab/core/process.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

struct Case {
  fs::path file;
  std::string name;  // the run folder's name: the file's stem, made unique
  Scenario scenario;
  int status = -1;
  double seconds = 0.0;
  std::vector<Verdict> verdicts;
  std::string error;  // why the run gave no verdicts
  bool pass() const {
    return error.empty() && std::all_of(verdicts.begin(), verdicts.end(), [](const Verdict& v) { return v.pass; });
  }
};

std::string last_line(const fs::path& log) {
  std::ifstream f(log);
  std::string line, last;
  while (std::getline(f, line)) {
    // A progress line is rewritten in place with \r: keep what follows the last one.
    const auto cr = line.find_last_of('\r');
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (!line.empty()) last = line;
  }
  return last;
}

// Text for XML: control characters other than tab and newline are not allowed in XML 1.0, and a log line may hold
// them (a progress line's \r, colour codes); invalid UTF-8 bytes become '?'.
std::string xml_text(const std::string& in) {
  std::string out;
  for (size_t i = 0; i < in.size(); ++i) {
    const auto c = static_cast<unsigned char>(in[i]);
    if (c < 0x20 && c != '\t' && c != '\n') continue;
    if (c < 0x80) {
      out += static_cast<char>(c);
      continue;
    }
    const size_t n = c >= 0xF0 && c < 0xF5 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c < 0xE0 ? 2 : 0;
    bool ok = n > 0 && i + n <= in.size();
    for (size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(in[i + k]) & 0xC0) == 0x80;
    if (!ok) {
      out += '?';
      continue;
    }
    out.append(in, i, n);
    i += n - 1;
  }
  return out;
}

std::string failure_text(const Case& c) {
  if (!c.error.empty()) return c.error;
  std::string text;
  for (const auto& v : c.verdicts)
    if (!v.pass)
      text +=
          (text.empty() ? "" : "; ") + v.expectation->figure + " = " + v.value + ", expected " + v.expectation->bound();
  return text;
}

void write_junit(const fs::path& file, const std::vector<Case>& cases, double seconds, const std::string& started) {
  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  auto suites = doc.append_child("testsuites");
  auto suite = suites.append_child("testsuite");
  int failures = 0, errors = 0, skipped = 0;
  for (const auto& c : cases) {
    if (c.status < 0) {
      ++skipped;
      continue;
    }
    if (!c.error.empty())
      ++errors;
    else if (!c.pass())
      ++failures;
  }
  for (auto node : {suites, suite}) {
    node.append_attribute("name") = "gazelab scenarios";
    node.append_attribute("tests") = static_cast<int>(cases.size());
    node.append_attribute("failures") = failures;
    node.append_attribute("errors") = errors;
    node.append_attribute("skipped") = skipped;
    node.append_attribute("time") = seconds;
  }
  char host[256] = "localhost";
  gethostname(host, sizeof host - 1);
  suite.append_attribute("hostname") = host;
  suite.append_attribute("timestamp") = started.c_str();
  for (const auto& c : cases) {
    auto tc = suite.append_child("testcase");
    tc.append_attribute("classname") = ("gazelab." + c.scenario.head.name).c_str();
    tc.append_attribute("name") = c.name.c_str();
    tc.append_attribute("file") = c.file.string().c_str();
    tc.append_attribute("time") = c.seconds;
    std::ostringstream detail;
    for (const auto& v : c.verdicts)
      detail << (v.pass ? "pass " : "FAIL ") << v.expectation->figure << " " << v.expectation->bound() << ": "
             << v.value << (v.expectation->why.empty() ? "" : " (" + v.expectation->why + ")") << "\n";
    if (c.status < 0) {
      tc.append_child("skipped").append_attribute("message") = "not run: the suite was interrupted";
    } else if (!c.error.empty()) {
      auto e = tc.append_child("error");
      e.append_attribute("message") = xml_text(c.error).c_str();
      e.append_attribute("type") = "run";
    } else if (!c.pass()) {
      auto f = tc.append_child("failure");
      f.append_attribute("message") = xml_text(failure_text(c)).c_str();
      f.append_attribute("type") = "expectation";
      f.text().set(xml_text(detail.str()).c_str());
    }
    tc.append_child("system-out").text().set(xml_text(detail.str()).c_str());
  }
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
  const fs::path tmp = file.string() + ".partial";
  if (!doc.save_file(tmp.c_str(), "  ")) throw std::runtime_error("cannot write " + tmp.string());
  fs::rename(tmp, file);
}

// What is left of a failed run: its folder, or the partial folder and the log.
std::string kept_path(const fs::path& dir, const std::string& name) {
  for (const fs::path& p : {dir / name, fs::path((dir / name).string() + ".partial"), dir / (name + ".log")})
    if (fs::exists(p)) return p.string();
  return (dir / (name + ".log")).string();
}

}  // namespace

std::string time_stamp(const char* format) {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, format, std::localtime(&now));
  return buf;
}

std::vector<fs::path> scenario_files(const std::vector<std::string>& inputs) {
  std::vector<fs::path> files;
  for (const auto& in : inputs) {
    if (fs::is_regular_file(in)) {
      files.emplace_back(in);
    } else if (fs::is_directory(in)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(in))
        if (e.is_regular_file() && e.path().extension() == ".yaml") found.push_back(e.path());
      if (found.empty()) throw ConfigError(in, 0, "", "no scenario (*.yaml) in this folder");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      throw ConfigError(in, 0, "", "no such scenario file or folder");
    }
  }
  return files;
}

fs::path create_fresh_dir(const fs::path& path) {
  if (!path.parent_path().empty()) create_output_dir(path.parent_path(), "--out");
  for (int i = 1;; ++i) {
    const fs::path p = i == 1 ? path : fs::path(path.string() + "-" + std::to_string(i));
    std::error_code ec;
    if (fs::create_directory(p, ec)) return p;
    if (ec) create_output_dir(p, "--out");  // throws: why it cannot be created
  }
}

int run_suite(const SuiteOptions& o, std::ostream& out, const std::atomic<bool>* interrupt) {
  // Every scenario is read and checked before any runs: bad input costs no run time.
  std::vector<Case> cases;
  std::set<std::string> names;
  std::vector<std::string> sets = o.sets;
  if (o.seed >= 0) sets.push_back("seed=" + std::to_string(o.seed));
  for (const auto& file : scenario_files(o.inputs)) {
    Case c;
    c.file = file;
    c.scenario = load_scenario(file, sets);
    if (!o.rig.empty()) c.scenario.rig = o.rig;
    check_rig(c.scenario, load_rig(c.scenario.rig));
    c.name = file.stem().string();
    for (int i = 2; names.count(c.name); ++i) c.name = file.stem().string() + "-" + std::to_string(i);
    names.insert(c.name);
    cases.push_back(std::move(c));
  }
  // Where the results go is checked before anything runs: an --out in use or an unwritable --junit is bad input.
  if (!o.out.empty() && fs::exists(o.out) && !(fs::is_directory(o.out) && fs::is_empty(o.out)))
    throw ConfigError(o.out.string(), 0, "--out", "already exists: give a new folder for the run folders");
  if (!o.junit.empty()) {
    if (!o.junit.parent_path().empty()) create_output_dir(o.junit.parent_path(), "--junit");
    const fs::path probe = o.junit.string() + ".partial";
    if (!std::ofstream(probe)) throw ConfigError(o.junit.string(), 0, "--junit", "cannot be written");
    fs::remove(probe);
  }
  const std::string started = time_stamp("%Y-%m-%dT%H:%M:%S");
  const fs::path dir = o.out.empty() ? create_fresh_dir(fs::path("runs") / ("test-" + time_stamp())) : o.out;
  create_output_dir(dir, "--out");
  const int jobs = std::max(1, o.jobs);
  std::vector<ProcessSpec> specs;
  for (const auto& c : cases) {
    ProcessSpec p{.argv = {self_for_spawn().string(), "run", c.file.string(), "--out", (dir / c.name).string()},
                  .env = renderer_threads_env(jobs),
                  .output = dir / (c.name + ".log")};
    if (!o.rig.empty()) p.argv.insert(p.argv.end(), {"--rig", o.rig});
    for (const auto& s : o.sets) p.argv.insert(p.argv.end(), {"--set", s});
    if (o.seed >= 0) p.argv.insert(p.argv.end(), {"--seed", std::to_string(o.seed)});
    specs.push_back(std::move(p));
  }
  out << "gazelab test: " << cases.size() << " scenario" << (cases.size() == 1 ? "" : "s") << ", " << jobs
      << " at a time, run folders in " << dir.string() << "\n";
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::vector<clock::time_point> began(cases.size());
  size_t done = 0;
  run_pool(
      specs, jobs, interrupt, [&](size_t i) { began[i] = clock::now(); },
      [&](size_t i, int status) {
        Case& c = cases[i];
        c.status = status;
        c.seconds = std::chrono::duration<double>(clock::now() - began[i]).count();
        const fs::path metrics = dir / c.name / "metrics.json";
        if (status == kTimedOut) {
          c.error = "the run took longer than --timeout " + std::to_string(static_cast<int>(o.timeout_s)) +
                    " s and was stopped";
        } else if (status != 0) {
          c.error = "the run failed (exit " + std::to_string(status) + "): " + last_line(dir / (c.name + ".log"));
        } else if (!fs::is_regular_file(metrics)) {
          c.error = "the run wrote no metrics.json";
        } else {
          try {
            c.verdicts = evaluate(c.scenario.expect, metrics);
          } catch (const std::runtime_error& e) {
            c.error = e.what();
          }
        }
        ++done;
        out << "[" << done << "/" << cases.size() << "] " << c.name << ": "
            << (c.pass()          ? "pass"
                : c.error.empty() ? "FAIL"
                                  : "ERROR")
            << " (" << c.verdicts.size() << " of " << c.scenario.expect.size() << " expectations evaluated, "
            << static_cast<int>(c.seconds) << " s)\n"
            << std::flush;
      },
      o.timeout_s);
  const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
  const bool stopped = interrupt && interrupt->load();

  // The table: one row per expectation (or per run that gave none).
  std::vector<std::array<std::string, 5>> rows{{"scenario", "figure", "bound", "value", "verdict"}};
  for (const auto& c : cases) {
    if (c.status < 0) {
      rows.push_back({c.name, "", "", "", "not run"});
    } else if (!c.error.empty()) {
      rows.push_back({c.name, "(run)", "exit 0", "exit " + std::to_string(c.status), "ERROR"});
    } else if (c.verdicts.empty()) {
      rows.push_back({c.name, "(no expectations)", "", "", "pass"});
    }
    for (const auto& v : c.verdicts)
      rows.push_back({c.name, v.expectation->figure, v.expectation->bound(), v.value, v.pass ? "pass" : "FAIL"});
  }
  std::array<size_t, 5> width{};
  for (const auto& r : rows)
    for (size_t k = 0; k < 5; ++k) width[k] = std::max(width[k], r[k].size());
  for (const auto& r : rows) {
    for (size_t k = 0; k < 5; ++k) {
      out << r[k];
      if (k + 1 < 5) out << std::string(width[k] - r[k].size() + 2, ' ');
    }
    out << "\n";
  }
  int passed = 0;
  for (const auto& c : cases) passed += c.status >= 0 && c.pass();
  out << passed << " of " << cases.size() << " scenarios passed in " << static_cast<int>(seconds) << " s\n";
  for (const auto& c : cases) {
    if (c.status < 0) continue;
    if (c.pass() && !o.keep) {
      std::error_code ec;
      fs::remove_all(dir / c.name, ec);
      fs::remove(dir / (c.name + ".log"), ec);
    } else if (!c.pass()) {
      out << "kept: " << kept_path(dir, c.name) << " (" << failure_text(c) << ")\n";
    }
  }
  if (!o.junit.empty()) {
    write_junit(o.junit, cases, seconds, started);
    out << "junit: " << o.junit.string() << "\n";
  }
  if (fs::is_empty(dir)) fs::remove(dir);
  if (stopped) return 130;
  return passed == static_cast<int>(cases.size()) ? 0 : 1;
}

}  // namespace gazelab
