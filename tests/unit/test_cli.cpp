// The command line as a new user meets it: --version, help, list, messages that name the choices, and a working
// tree's own files (a clone) found before the installed ones, with run folders that rerun in another clone.

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "gazelab/core/version.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace gazelab;

namespace {

const fs::path kSource = fs::path(GAZELAB_TEST_DATA).parent_path().parent_path();

// Runs a shell command and collects its output (stdout and stderr) and exit code.
test::Process shell(const std::string& cmd) {
  test::Process p;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return p;
  std::array<char, 4096> buf{};
  while (size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) p.output.append(buf.data(), n);
  const int status = pclose(pipe);
  p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return p;
}

// gazelab run from folder `dir`, with no GAZELAB_DATA_DIR unless `env` sets one.
test::Process gazelab_in(const fs::path& dir, const std::string& args, const std::string& env = "") {
  return shell("cd '" + dir.string() + "' && env -u GAZELAB_DATA_DIR " + env + " " + GAZELAB_BINARY + " " + args);
}

// A working tree laid out as a clone of this repository: models/, rigs/ and scenarios/ copied from the source.
fs::path make_clone(const std::string& name) {
  const fs::path dir = test::scratch_dir(name);
  for (const char* sub : {"models", "rigs", "scenarios"})
    fs::copy(kSource / sub, dir / sub, fs::copy_options::recursive);
  return dir;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(Cli, VersionIsTheLibrarysAndTheCommitTheSourceIsAt) {
  const auto p = test::run_gazelab("--version");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(p.output, m, std::regex(R"(^gazelab (\d+\.\d+\.\d+) \(([^)]+)\)\n$)"))) << p.output;
  EXPECT_EQ(m[1].str(), version());
  EXPECT_EQ(m[2].str(), git_commit());
  // The commit is the source tree's HEAD (when it is a git checkout with git installed), so a stale build shows.
  const auto head = shell("git -C '" + kSource.string() + "' rev-parse --short=12 HEAD");
  if (head.exit_code == 0) {
    EXPECT_EQ(m[2].str().substr(0, 12), head.output.substr(0, 12)) << "rebuild: the binary is from another commit";
  } else {
    EXPECT_EQ(m[2].str(), "unknown");
  }
}

TEST(Cli, HelpForEveryCommandAndTheChoicesForAnUnknownOne) {
  const auto all = test::run_gazelab("help");
  EXPECT_EQ(all.exit_code, 0) << all.output;
  for (const char* cmd : {"run", "view", "check", "replay", "hw", "report", "test", "sweep", "list"}) {
    EXPECT_TRUE(has(all.output, std::string("  ") + cmd + " ")) << cmd << " missing from:\n" << all.output;
  }
  const auto run = test::run_gazelab("help run");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(has(run.output, "--no-report")) << run.output;
  EXPECT_FALSE(has(run.output, "--junit")) << "help run printed another command's options:\n" << run.output;
  const auto bad = test::run_gazelab("help rnu");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(has(bad.output, "no command 'rnu'") && has(bad.output, "run, view, check")) << bad.output;
  // No command at all: the help, and the exit code of bad input (nothing was done).
  const auto none = test::run_gazelab("");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(has(none.output, "Subcommands:") && has(none.output, "gazelab help COMMAND")) << none.output;
}

TEST(Cli, ListsTheHeadsAndScenariosOnDiskAndAHeadsJoints) {
  const auto heads = gazelab_in(kSource, "list heads");
  ASSERT_EQ(heads.exit_code, 0) << heads.output;
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(kSource / "models/heads")) {
    if (!fs::is_regular_file(e.path() / "head.yaml")) continue;
    ++n;
    const HeadSpec h = load_head(e.path().string());
    EXPECT_TRUE(has(heads.output, "  " + h.name + ": " + std::to_string(h.joints.size()) + " joints, cameras " +
                                      h.dominant().name + " (dominant)"))
        << h.name << ":\n"
        << heads.output;
  }
  EXPECT_GE(n, 4u);

  const auto scenarios = gazelab_in(kSource, "list scenarios");
  ASSERT_EQ(scenarios.exit_code, 0) << scenarios.output;
  for (const auto& e : fs::directory_iterator(kSource / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_TRUE(has(scenarios.output, "  " + e.path().stem().string() + ": head ")) << e.path() << "\n"
                                                                                    << scenarios.output;
  }
  EXPECT_FALSE(has(scenarios.output, "does not load")) << scenarios.output;

  const auto joints = gazelab_in(kSource, "list joints --head babybot");
  ASSERT_EQ(joints.exit_code, 0) << joints.output;
  for (const auto& j : load_head("babybot").joints) EXPECT_TRUE(has(joints.output, "  " + j.name + " ")) << j.name;
  const auto no_head = test::run_gazelab("list joints");
  EXPECT_EQ(no_head.exit_code, 2);
  EXPECT_TRUE(has(no_head.output, "--head")) << no_head.output;
  const auto bad = test::run_gazelab("list trackerz");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(has(bad.output, "heads, scenarios, joints, trackers, controllers")) << bad.output;
  // One kind alone: its section, none of the others.
  const auto trackers = test::run_gazelab("list trackers");
  EXPECT_TRUE(has(trackers.output, "democratic:") && !has(trackers.output, "controllers (")) << trackers.output;
}

TEST(Cli, AnUnknownJointNamesTheHeadsJoints) {
  const auto p = gazelab_in(kSource, "hw jog --rig rigs/uc9_emulated.yaml --joint left_eye_pann --deg 3");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_TRUE(has(p.output, "left_eye_pann") && has(p.output, "its joints: ") && has(p.output, "left_eye_pan,"))
      << p.output;
  const auto s = test::run_gazelab("check " + (kSource / "scenarios/uc9_step.yaml").string() +
                                   " --set initial_pose.left_eye_pann=3");
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_TRUE(has(s.output, "its joints: neck_pan, neck_tilt, left_eye_pan")) << s.output;
}

// The clone's own rig is the one a scenario of the clone runs on, wherever gazelab is called from; with
// GAZELAB_DATA_DIR set to the source tree (the twin), the clone's broken rig goes unread.
TEST(Cli, AClonesScenarioUsesTheClonesFiles) {
  const fs::path clone = make_clone("clone");
  std::ofstream(clone / "rigs/sim.yaml") << "# broken on purpose\nactuators:\n  type: sim_typo\n";
  const std::string scenario = (clone / "scenarios/uc9_pendulum.yaml").string();
  const auto broken = gazelab_in(fs::temp_directory_path(), "check " + scenario);
  EXPECT_EQ(broken.exit_code, 2) << broken.output;
  EXPECT_TRUE(has(broken.output, (clone / "rigs/sim.yaml").string() + ":3: actuators")) << broken.output;
  const auto installed =
      gazelab_in(fs::temp_directory_path(), "check " + scenario, "GAZELAB_DATA_DIR=" + kSource.string());
  EXPECT_EQ(installed.exit_code, 0) << installed.output;
  EXPECT_TRUE(has(installed.output, "rig " + (kSource / "rigs/sim.yaml").string())) << installed.output;
  fs::remove_all(clone);
}

// A run's scenario.yaml names its files relative to the working tree: copied into another clone (the first one
// gone), it runs there on that clone's files and logs the same bytes.
TEST(Cli, ARunsScenarioRerunsInAnotherCloneWithTheSameLog) {
  const fs::path a = make_clone("clone-a");
  const fs::path b = make_clone("clone-b");
  const auto first = gazelab_in(a, "run scenarios/uc9_step.yaml --set duration=1 --no-report --out runs/first");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string as_run = test::read_file(a / "runs/first/scenario.yaml");
  EXPECT_FALSE(has(as_run, a.string())) << "an absolute path of the first clone:\n" << as_run;
  EXPECT_FALSE(has(as_run, kSource.string())) << "an absolute path of the source tree:\n" << as_run;
  fs::create_directories(b / "mine");
  fs::copy_file(a / "runs/first/scenario.yaml", b / "mine/again.yaml");
  const std::string log = test::read_file(a / "runs/first/log.csv");
  fs::remove_all(a);
  const auto again = gazelab_in(b, "run mine/again.yaml --no-report --out runs/again");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(test::read_file(b / "runs/again/log.csv"), log);
  // It read the second clone's rig: broken there, the copy is refused naming it.
  std::ofstream(b / "rigs/sim.yaml") << "actuators: {type: sim_typo}\n";
  const auto refused = gazelab_in(b, "check mine/again.yaml");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(has(refused.output, (b / "rigs/sim.yaml").string() + ":1: actuators")) << refused.output;
  fs::remove_all(b);
}
