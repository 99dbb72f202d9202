// The command line as a new user meets it: --version, help, list, messages that name the choices, and a working
// tree's own files (a clone) found before the installed ones, with run folders that rerun in another clone.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "gazelab/core/version.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/scenario/reference.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace gazelab;

namespace {

const fs::path kSource = fs::path(GAZELAB_TEST_DATA).parent_path().parent_path();

test::Process shell(const std::string& cmd) { return test::run_shell(cmd); }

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
  for (const char* cmd :
       {"run", "view", "check", "replay", "hw", "report", "test", "sweep", "list", "schema", "init", "help"}) {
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
  // It read the second clone's head and rig: broken there, the copy is refused naming each.
  const std::string head = test::read_file(b / "models/heads/uc9/head.yaml");
  std::ofstream(b / "models/heads/uc9/head.yaml") << "joints: {}\n";
  const auto no_head = gazelab_in(b, "check mine/again.yaml");
  EXPECT_EQ(no_head.exit_code, 2);
  EXPECT_TRUE(has(no_head.output, (b / "models/heads/uc9/head.yaml").string())) << no_head.output;
  std::ofstream(b / "models/heads/uc9/head.yaml") << head;
  std::ofstream(b / "rigs/sim.yaml") << "actuators: {type: sim_typo}\n";
  const auto refused = gazelab_in(b, "check mine/again.yaml");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(has(refused.output, (b / "rigs/sim.yaml").string() + ":1: actuators")) << refused.output;
  fs::remove_all(b);
}

// A run folder outside the tree its files came from names them absolutely (and the rig as its own copy), so it
// reloads there; a rig given relative to a subfolder of the tree is named relative to the tree.
TEST(Cli, RunFoldersOutsideTheTreeAndRelativeRigsReloadAsTheyRan) {
  const fs::path a = make_clone("clone-out");
  const fs::path outside = test::scratch_dir("outside");
  const auto run =
      gazelab_in(a / "scenarios", "run uc9_step.yaml --set duration=1.5 --no-report --out " + (outside / "r").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string as_run = test::read_file(outside / "r/scenario.yaml");
  EXPECT_TRUE(has(as_run, "\nhead: " + (a / "models/heads/uc9/head.yaml").string() + "\n")) << as_run;
  EXPECT_TRUE(has(as_run, "\nrig: rig.yaml\n")) << as_run;
  const auto again = gazelab_in(fs::temp_directory_path(), "run " + (outside / "r/scenario.yaml").string() +
                                                               " --no-report --out " + (outside / "again").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(test::read_file(outside / "again/log.csv"), test::read_file(outside / "r/log.csv"));

  const auto relative = gazelab_in(a / "scenarios",
                                   "run uc9_step.yaml --set duration=1.5 --no-report "
                                   "--rig ../rigs/uc9_emulated.yaml --out ../runs/rel");
  ASSERT_EQ(relative.exit_code, 0) << relative.output;
  const std::string rel = test::read_file(a / "runs/rel/scenario.yaml");
  EXPECT_TRUE(has(rel, "\nrig: rigs/uc9_emulated.yaml\n")) << rel;
  EXPECT_EQ(gazelab_in(fs::temp_directory_path(), "check " + (a / "runs/rel/scenario.yaml").string()).exit_code, 0);
  fs::remove_all(a);
  fs::remove_all(outside);
}

// gazelab schema: every key of the scenario and of each component, with type, default, unit and meaning. The
// defaults are the ones a scenario that leaves a key out runs with.
TEST(Cli, SchemaListsEveryKeyWithItsDefaultAndMeaning) {
  const auto p = test::run_gazelab("schema scenario");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_TRUE(has(p.output, "  latency: number in [0, 1], default 0, s\n")) << p.output;
  EXPECT_TRUE(has(p.output, "  cameras.fps: number in (0, 1000], default 30, Hz\n")) << p.output;
  EXPECT_TRUE(has(p.output, "  gyro.stall: freeze | drop, default freeze\n")) << p.output;
  const auto di = test::run_gazelab("schema democratic");
  ASSERT_EQ(di.exit_code, 0) << di.output;
  EXPECT_TRUE(has(di.output, "tracker democratic (scenario: tracker: {type: NAME, ...})")) << di.output;
  EXPECT_TRUE(has(di.output, "  alpha_reliability: ")) << di.output;
  EXPECT_FALSE(has(di.output, "controller ")) << "one component only:\n" << di.output;
  const auto bad = test::run_gazelab("schema democratik");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(has(bad.output, "no component 'democratik'") && has(bad.output, "democratic, ")) << bad.output;
  // Every key says what it is: a key added without .doc() fails here.
  const auto keys = undocumented_keys();
  EXPECT_TRUE(keys.empty()) << keys.size() << " keys without a meaning, the first: " << keys.front();
}

// docs/scenario-reference.md is what the program says (scripts/gen_reference.sh writes it); changing a key's
// description without regenerating it fails here.
TEST(Cli, TheReferenceIsNotStale) {
  const auto p = test::run_gazelab("schema --markdown");
  ASSERT_EQ(p.exit_code, 0);
  const std::string file = test::read_file(kSource / "docs/scenario-reference.md");
  EXPECT_EQ(file, p.output) << "docs/scenario-reference.md is stale: run scripts/gen_reference.sh";
  // Its twin: the comparison tells a reference with one key's meaning changed apart.
  std::string changed = file;
  const auto at = changed.find("| `latency` |");
  ASSERT_NE(at, std::string::npos);
  changed.insert(changed.find(" |\n", at), " (edited)");
  EXPECT_NE(changed, p.output);
}

// gazelab init: a commented starting scenario for every head, which check accepts as it is.
TEST(Cli, InitWritesAStartingScenarioThatChecks) {
  const fs::path dir = test::scratch_dir("init");
  for (const auto& e : fs::directory_iterator(kSource / "models/heads")) {
    if (!fs::is_regular_file(e.path() / "head.yaml")) continue;
    const std::string head = e.path().filename().string();
    const fs::path file = dir / (head + ".yaml");
    const auto p = gazelab_in(kSource, "init " + file.string() + " --head " + head);
    ASSERT_EQ(p.exit_code, 0) << p.output;
    const std::string text = test::read_file(file);
    EXPECT_TRUE(has(text, "\nhead: " + head + "\n")) << text;
    EXPECT_TRUE(has(text, "\n# simulated time the run lasts (s)\nduration: 10\n")) << text;
    const auto checked = gazelab_in(kSource, "check " + file.string());
    EXPECT_EQ(checked.exit_code, 0) << head << ": " << checked.output;
    // A second init over it is refused and leaves it as it was.
    const auto again = gazelab_in(kSource, "init " + file.string() + " --head " + head);
    EXPECT_EQ(again.exit_code, 2);
    EXPECT_EQ(test::read_file(file), text);
  }
  const auto bad = test::run_gazelab("init " + (dir / "x.yaml").string() + " --head nohead");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "x.yaml"));
  fs::remove_all(dir);
}

// Progress off a terminal (a CI log, a pipe): one line per 10% of the run, never a carriage return; on a terminal
// (script(1) gives the run one) it updates in place.
TEST(Cli, ProgressIsOneLinePerTenPercentOffATerminal) {
  const fs::path dir = test::scratch_dir("progress");
  const std::string args = "run " + (kSource / "scenarios/uc9_step.yaml").string() + " --set duration=1 --no-report";
  const auto piped = test::run_gazelab(args + " --out " + (dir / "piped").string());
  ASSERT_EQ(piped.exit_code, 0) << piped.output;
  EXPECT_EQ(piped.output.find('\r'), std::string::npos) << piped.output;
  size_t lines = 0;
  for (size_t at = 0; (at = piped.output.find("] t = ", at)) != std::string::npos; ++at) ++lines;
  EXPECT_GE(lines, 10u) << piped.output;  // 0%, 10%, ..., the last frame
  EXPECT_LE(lines, 12u) << piped.output;
  const auto tty = shell("script -qec \"" + std::string(GAZELAB_BINARY) + " " + args + " --out " +
                         (dir / "tty").string() + "\" /dev/null");
  ASSERT_EQ(tty.exit_code, 0) << tty.output;
  EXPECT_NE(tty.output.find("\r["), std::string::npos) << "no in-place update on a terminal:\n" << tty.output;
  fs::remove_all(dir);
}
