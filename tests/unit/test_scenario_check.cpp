// `gazelab check` and `gazelab run` reject bad scenarios and models with one message naming file, line and key,
// exit code 2, and no run folder.

#include <gtest/gtest.h>

#include "gazelab/core/error.hpp"
#include "gazelab/scenario/rig.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

const std::string kData = GAZELAB_TEST_DATA;

struct Case {
  const char* file;
  int line;
  const char* key;
  const char* words;  // part of the message
};

class BadScenario : public ::testing::TestWithParam<Case> {};

TEST_P(BadScenario, CheckNamesFileLineAndKey) {
  const Case c = GetParam();
  const std::string path = kData + "/" + c.file;
  const auto p = test::run_gazelab("check " + path);
  EXPECT_EQ(p.exit_code, 2) << p.output;
  std::string where = path + ":" + std::to_string(c.line) + ": ";
  if (*c.key) where += std::string(c.key) + ": ";
  EXPECT_NE(p.output.find(where), std::string::npos) << "expected '" << where << "' in: " << p.output;
  EXPECT_NE(p.output.find(c.words), std::string::npos) << p.output;
  // One message: a single line of output.
  EXPECT_EQ(std::count(p.output.begin(), p.output.end(), '\n'), 1) << p.output;
}

INSTANTIATE_TEST_SUITE_P(
    Rejections, BadScenario,
    ::testing::Values(Case{"bad_missing_head.yaml", 2, "head", "head model not found"},
                      Case{"bad_unknown_key.yaml", 5, "cameras.hieght", "unknown key"},
                      Case{"bad_negative_duration.yaml", 3, "duration", "must be greater than 0"},
                      Case{"bad_resolution.yaml", 4, "cameras.width", "larger than the off-screen buffer 640x480"},
                      Case{"bad_malformed.yaml", 4, "", "malformed YAML"},
                      Case{"bad_step_joint.yaml", 7, "controller.steps[1].joint", "has no joint 'tail_wag'"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      return name;
    });

TEST(BadModel, NamesTheModelFileLineAndElement) {
  const auto p = test::run_gazelab("check " + kData + "/bad_model.yaml");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  const std::string where = kData + "/bad_head/bad_head.xml:5: colour: ";
  EXPECT_NE(p.output.find(where), std::string::npos) << p.output;
}

TEST(BadScenarioRun, LeavesNoRunFolder) {
  const auto dir = test::scratch_dir("badrun");
  const auto out = dir / "run";
  const auto p = test::run_gazelab("run " + kData + "/bad_negative_duration.yaml --out " + out.string());
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".partial"));
}

// Bad command-line input: one line naming the option or the file, exit 2, no run folder.
TEST(CommandLine, BadSeedsFilesAndOutputFoldersGetOneClearLine) {
  const std::string path = data_dir().string() + "/scenarios/uc9_pendulum_watch.yaml";
  const auto dir = test::scratch_dir("cli");
  const auto blocker = dir / "file";
  std::ofstream(blocker) << "x\n";
  struct Bad {
    std::string args, words;
  };
  for (const Bad& b :
       std::vector<Bad>{{"check " + path + " --seed abc",
                         "--seed: expected a whole number from 0 to 9223372036854775807, got 'abc'"},
                        {"check " + path + " --seed -3", "got '-3'"},
                        {"check " + path + " --seed 9223372036854775808", "got '9223372036854775808'"},
                        {"check /dev/null", "/dev/null: not a regular file: give a YAML file"},
                        {"check " + dir.string(), dir.string() + ": is a folder: give a YAML file"},
                        {"check " + path + " --rig /dev/null", "/dev/null: not a regular file"},
                        {"run " + path + " --set duration=0.2 --out " + (blocker / "run").string(),
                         (blocker / "run").string() + ": --out: cannot create the folder (Not a directory)"},
                        {"test " + path + " --out " + (blocker / "runs").string(),
                         (blocker / "runs").string() + ": --out: cannot create the folder (Not a directory)"},
                        {"test " + path + " --junit " + (blocker / "j.xml").string(),
                         blocker.string() + ": --junit: cannot create the folder"}}) {
    const auto p = test::run_gazelab(b.args);
    EXPECT_EQ(p.exit_code, 2) << b.args << "\n" << p.output;
    EXPECT_NE(p.output.find(b.words), std::string::npos) << b.args << "\n" << p.output;
    EXPECT_EQ(p.output.find("filesystem error"), std::string::npos) << p.output;
    EXPECT_LE(p.output.size(), 300u) << p.output;
  }
  // The twin: a good seed and a creatable folder pass the same checks.
  EXPECT_EQ(test::run_gazelab("check " + path + " --seed 9223372036854775807").exit_code, 0);
  const auto good = test::run_gazelab(
      "run " + path + " --set duration=0.2 --set controller_start=0 --no-report --out " + (dir / "new/run").string());
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "new/run/summary.json"));
}

TEST(Overrides, SetIsCheckedLikeTheFile) {
  const std::string path = data_dir().string() + "/scenarios/uc9_pendulum_watch.yaml";
  auto p = test::run_gazelab("check " + path + " --set duration=-1");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("duration: must be greater than 0"), std::string::npos) << p.output;
  p = test::run_gazelab("check " + path + " --set cameras.depth=3");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("cameras.depth: unknown key"), std::string::npos) << p.output;
  const Scenario s = load_scenario(path, {"cameras.width=320", "cameras.height=240", "stimulus.length=0.5"});
  EXPECT_EQ(s.cameras.width, 320);
  EXPECT_EQ(s.cameras.height, 240);
  EXPECT_DOUBLE_EQ(s.stimulus.as<PendulumSpec>().length, 0.5);
}

// DI's blur sizes are settings (target: face sets the paper's 7x7 and 5x5, a key after it in the schema overrides):
// an even or fractional size is refused at its key, an odd one passes.
TEST(Overrides, DemocraticBlursMustBeOddWholeNumbers) {
  const std::string path = data_dir().string() + "/scenarios/uc9_face.yaml";
  for (const char* bad : {"tracker.motion_blur=4", "tracker.color_blur=5.5"}) {
    const auto p = test::run_gazelab("check " + path + " --set " + bad);
    EXPECT_EQ(p.exit_code, 2) << bad << ": " << p.output;
    EXPECT_NE(p.output.find("must be an odd whole number of pixels"), std::string::npos) << p.output;
  }
  const auto p = test::run_gazelab("check " + path + " --set tracker.motion_blur=11 --set tracker.motion_interval=3");
  EXPECT_EQ(p.exit_code, 0) << p.output;
}

// The nose tracker's gradient kernel is the same kind of size: an even one is refused at its key (file, line, key),
// not by the tracker once the run has started; an odd one passes.
TEST(Overrides, TheNoseGradientKernelMustBeOdd) {
  const std::string path = data_dir().string() + "/scenarios/ptz_step.yaml";
  const auto bad = test::run_gazelab("check " + path + " --set tracker.gradient_kernel=4");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("tracker.gradient_kernel"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("must be an odd whole number of pixels, got 4"), std::string::npos) << bad.output;
  const auto good = test::run_gazelab("check " + path + " --set tracker.gradient_kernel=5");
  EXPECT_EQ(good.exit_code, 0) << good.output;
}

// DI's occlusion hold finds the merge by the sub-pixel read-out and coasts on the world's directions: without
// either it is refused at its own key (file, line, key), not left to do nothing; with both it passes.
TEST(Overrides, TheOcclusionHoldNeedsTheReadOutAndTheWorldsPrediction) {
  const std::string path = data_dir().string() + "/scenarios/uc9_face_best.yaml";
  for (const char* off : {"tracker.world_prediction=false", "tracker.subpixel=false"}) {
    const auto bad = test::run_gazelab("check " + path + " --set " + off);
    EXPECT_EQ(bad.exit_code, 2) << off << ": " << bad.output;
    EXPECT_NE(bad.output.find("uc9_face_best.yaml:"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("tracker.occlusion_hold: needs subpixel: true"), std::string::npos) << bad.output;
  }
  const auto good =
      test::run_gazelab("check " + path + " --set tracker.world_prediction=false --set tracker.occlusion_hold=false");
  EXPECT_EQ(good.exit_code, 0) << good.output;
}

TEST(ShippedScenarios, AllPassCheck) {
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const auto p = test::run_gazelab("check " + entry.path().string());
    EXPECT_EQ(p.exit_code, 0) << entry.path() << ": " << p.output;
  }
}

TEST(Rig, UnknownBackendIsNamed) {
  const auto dir = test::scratch_dir("rig");
  std::ofstream(dir / "rig.yaml") << "actuators: sim\ncameras: {type: webcam}\n";
  const std::string path = data_dir().string() + "/scenarios/uc9_pendulum_watch.yaml";
  const auto p = test::run_gazelab("check " + path + " --rig " + (dir / "rig.yaml").string());
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find((dir / "rig.yaml").string() + ":2: cameras: backend 'webcam'"), std::string::npos)
      << p.output;
}

TEST(Rig, FaultsAreForAnEmulatedLineAndEachKeyIsChecked) {
  const auto dir = test::scratch_dir("rig-faults");
  const std::string path = data_dir().string() + "/scenarios/babybot_track_best.yaml";
  auto check = [&](const std::string& port, const std::string& faults) {
    std::ofstream(dir / "rig.yaml") << "head: babybot\nactuators:\n  type: dynamixel\n  port: " << port
                                    << "\n  baud: 1000000\n  joints: {neck_pan: {id: 1}}\n  faults: " << faults
                                    << "\ncameras: sim\n";
    return test::run_gazelab("check " + path + " --rig " + (dir / "rig.yaml").string());
  };
  const std::string file = (dir / "rig.yaml").string();
  auto p = check("emulated", "[{fault: melt, at: 1}]");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find(file + ":7: actuators.faults[0].fault: expected drop, corrupt"), std::string::npos)
      << p.output;
  p = check("/dev/ttyUSB9", "[{fault: drop, at: 1}]");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find(file + ":7: actuators.faults: faults are injected on an emulated line only"),
            std::string::npos)
      << p.output;
  p = check("emulated", "[{fault: stall, on: replies, at: 1}]");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("actuators.faults[0].on: a stall cuts the line both ways"), std::string::npos) << p.output;
  p = check("emulated", "[{fault: drop, at: 1, times: 1.5}]");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("actuators.faults[0].times: expected a whole number"), std::string::npos) << p.output;
  // The twin: a good one loads, with its line.
  const Rig rig = [&] {
    check("emulated", "[{fault: corrupt, on: replies, at: 2.5, times: 3}]");
    return load_rig(dir / "rig.yaml");
  }();
  ASSERT_EQ(rig.actuators.faults.size(), 1u);
  EXPECT_EQ(describe(rig.actuators.faults[0]), "corrupt 3 replies from 2.5 s");
  EXPECT_EQ(rig.actuators.faults[0].line, 7);
}

TEST(Scenario, SensingFaultsNameACameraOfTheHead) {
  const std::string path = data_dir().string() + "/scenarios/uc9_pendulum_watch.yaml";
  const auto p = test::run_gazelab("check " + path + " --set \"faults=[{fault: freeze, camera: nose, at: 1}]\"");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("faults[0].camera: head uc9 has no camera 'nose' (cameras: left_eye, right_eye)"),
            std::string::npos)
      << p.output;
  const Scenario s = load_scenario(path, {"faults=[{fault: stop, camera: right_eye, at: 1, seconds: 2}]"});
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].kind, SensingFault::Kind::stop);
  EXPECT_EQ(s.faults[0].camera, "right_eye");
  EXPECT_DOUBLE_EQ(s.faults[0].seconds, 2.0);
}

}  // namespace
}  // namespace gazelab

namespace gazelab {
namespace {

TEST(Distractor, NamingOneSwitchesItOnUnlessItSaysOtherwise) {
  const auto face = data_dir() / "scenarios/uc9_face_best.yaml";
  EXPECT_TRUE(load_scenario(face).distractor.enabled);
  EXPECT_FALSE(load_scenario(data_dir() / "scenarios/uc9_face.yaml").distractor.enabled);  // named, enabled: false
  EXPECT_FALSE(load_scenario(face, {"distractor.enabled=false"}).distractor.enabled);
  EXPECT_FALSE(load_scenario(data_dir() / "scenarios/uc9_step.yaml").distractor.enabled);  // none named
}

// A disturbance moves a world joint the head does not drive, a gyro fault needs a head with a gyro: each refusal
// names the file, the line and the key, and check exits 2.
// Scenario files that check must refuse: each with exit code 2, the message at file:line: key, and its words.
struct CheckCase {
  std::string yaml, where, words;
};
void expect_refused_at(const std::filesystem::path& dir, const std::vector<CheckCase>& cases) {
  for (const auto& c : cases) {
    std::ofstream(dir / "s.yaml") << c.yaml;
    const auto p = test::run_gazelab("check " + (dir / "s.yaml").string());
    EXPECT_EQ(p.exit_code, 2) << c.yaml << p.output;
    EXPECT_NE(p.output.find((dir / "s.yaml").string() + c.where), std::string::npos) << c.yaml << p.output;
    EXPECT_NE(p.output.find(c.words), std::string::npos) << c.yaml << p.output;
  }
}

TEST(Disturbance, ABadJointOrAGyroTheHeadLacksIsRefusedAtItsLine) {
  const auto dir = test::scratch_dir("disturbance");
  const std::vector<CheckCase> cases = {
      {"head: babybot\ndisturbance:\n  joint: neck_pan\n", ":3: disturbance.joint: ", "is driven by head babybot"},
      {"head: babybot\ndisturbance:\n  joint: elbow\n", ":3: disturbance.joint: ", "no limited hinge named 'elbow'"},
      {"head: babybot\ndisturbance:\n  sines: [{amplitude_deg: 5, freq_hz: 1}]\n", ":3: disturbance: ", "needs joint"},
      {"head: babybot\ndisturbance:\n  joint: torso_yaw\n  steps: [{t: 2, deg: 5}, {t: 1, deg: 0}]\n",
       ":4: disturbance.steps[1].t: ", "steps go in time order"},
      {"head: uc9\ngyro: {stall_at: 3}\n", ":2: gyro: ", "has no gyro"},
  };
  expect_refused_at(dir, cases);
  // The twin: the torso, moved in time order, checks.
  std::ofstream(dir / "s.yaml") << "head: babybot\ndisturbance:\n  joint: torso_yaw\n  steps: [{t: 1, deg: 5}]\n";
  EXPECT_EQ(test::run_gazelab("check " + (dir / "s.yaml").string()).exit_code, 0);
  std::filesystem::remove_all(dir);
}

TEST(Keys, AKeyThatIsNotAWordIsRefusedAtItsLine) {
  const auto dir = test::scratch_dir("keys");
  std::ofstream(dir / "s.yaml") << "head: uc9\ninitial_pose:\n  [a, b]: 3\n";
  const auto p = test::run_gazelab("check " + (dir / "s.yaml").string());
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find((dir / "s.yaml").string() + ":3: initial_pose: expected a plain key"), std::string::npos)
      << p.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazelab

namespace gazelab {
namespace {

TEST(RigFiles, EveryShippedRigWritesBackToItself) {
  const auto dir = test::scratch_dir("rigs");
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() / "rigs")) {
    SCOPED_TRACE(entry.path().string());
    const Rig rig = load_rig(entry.path());
    const std::string written = to_yaml(rig);
    std::ofstream(dir / "rig.yaml") << written;
    const Rig again = load_rig(dir / "rig.yaml");
    EXPECT_EQ(to_yaml(again), written);
    EXPECT_EQ(again.actuators.joints.size(), rig.actuators.joints.size());
    for (size_t i = 0; i < rig.actuators.joints.size(); ++i) {
      EXPECT_EQ(again.actuators.joints[i].channel, rig.actuators.joints[i].channel);
      EXPECT_EQ(again.actuators.joints[i].table, rig.actuators.joints[i].table);
    }
    EXPECT_EQ(again.cameras.sources, rig.cameras.sources);
    EXPECT_EQ(again.actuators.device, rig.actuators.device);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazelab

namespace gazelab {
namespace {

// `gazelab list` names every registered component with its defaults, and what it prints is input the scenario
// reader takes back: each listed tracker, controller and stimulus, set with exactly those options, checks on a head
// it suits (uc9's position servos, or the Babybot's velocity drives).
TEST(List, EveryComponentsDefaultsAreValidInput) {
  const auto p = test::run_gazelab("list");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  std::istringstream lines(p.output);
  std::string line, kind, name;
  int checked = 0;
  const std::vector<std::string> scenarios = {(data_dir() / "scenarios/uc9_step.yaml").string(),
                                              (data_dir() / "scenarios/babybot_jacobian.yaml").string()};
  while (std::getline(lines, line)) {
    if (!line.empty() && line[0] != ' ') kind = line.substr(0, line.find(' '));
    if (line.rfind("  ", 0) == 0 && line.rfind("    ", 0) != 0) name = line.substr(2, line.find(':') - 2);
    if (line.rfind("    {", 0) != 0) continue;
    const std::string options = line.substr(5, line.size() - 6);
    const std::string key = kind == "trackers" ? "tracker" : kind == "controllers" ? "controller" : "stimulus";
    if (kind != "trackers" && kind != "controllers" && kind != "stimuli") continue;
    const std::string value = "{type: " + name + (options.empty() ? "" : ", " + options) + "}";
    std::string outputs;
    bool ok = false;
    for (const auto& scenario : scenarios) {
      const auto c = test::run_gazelab("check " + scenario + " --set '" + key + "=" + value + "'");
      ok = ok || c.exit_code == 0;
      outputs += c.output;
    }
    EXPECT_TRUE(ok) << key << "=" << value << "\n" << outputs;
    ++checked;
  }
  EXPECT_EQ(checked, 19);  // 7 trackers, 6 controllers, 6 stimuli
  for (const char* name : {"hobby_servo", "dc_velocity", "identified", "visca", "minissc", "maestro", "v4l2"})
    EXPECT_NE(p.output.find(std::string("  ") + name + ": "), std::string::npos) << name;
}

}  // namespace
}  // namespace gazelab

namespace gazelab {
namespace {

TEST(PtzScenario, ABadActuatorOverridePersonOrGainIsRefusedAtItsLine) {
  const auto dir = test::scratch_dir("ptz-check");
  const std::vector<CheckCase> cases = {
      {"head: ptz_stereo\nactuator_override:\n  axes: [yaw]\n  model: visca\n",
       ":3: actuator_override.axes: ", "unknown axis 'yaw'"},
      {"head: ptz_stereo\nactuator_override:\n  axes: [pan]\n  model: warp\n",
       ":4: actuator_override.model: ", "unknown actuator model 'warp'"},
      {"head: ptz_stereo\nactuator_override:\n  axes: [pan]\n  model: visca\n  speed_deg_s: -3\n",
       ":5: actuator_override.speed_deg_s: ", ""},
      {"head: pantilt\nactuator_override:\n  axes: [zoom]\n  model: visca\n",
       ":3: actuator_override.axes: ", "has no joint on these axes"},
      {"head: ptz_stereo\nstimulus:\n  type: person\n  from: [0, 0]\n", ":4: stimulus.from: ", "expected [x, y, z]"},
      {"head: ptz_stereo\nstimulus:\n  type: person\n  to: [0, 0, -1]\n", ":4: stimulus.to: ", "in front of the rig"},
      {"head: ptz_stereo\ncontroller:\n  type: ptz\n  pan_range_deg: [10, -10]\n",
       ":4: controller.pan_range_deg: ", "low must be below high"},
      // A controller sending rates to cameras that take absolute moves.
      {"head: ptz_stereo\ncontroller:\n  type: centring\n  mode: velocity\n",
       ":4: controller.mode: ", "sends velocity commands"},
  };
  expect_refused_at(dir, cases);
  // The twin: DC velocity drives in their place take those rates.
  std::ofstream(dir / "s.yaml") << "head: ptz_stereo\nactuator_override: {axes: [pan, tilt], model: dc_velocity}\n"
                                   "controller: {type: centring, mode: velocity}\n";
  const auto ok = test::run_gazelab("check " + (dir / "s.yaml").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(PtzScenario, CheckPrintsTheStabilityIntervalAndWarnsOutsideIt) {
  const auto dir = test::scratch_dir("ptz-interval");
  std::ofstream(dir / "s.yaml") << "head: ptz_stereo\nlatency: 0.48\ncontroller: {type: ptz, kc: 0.5}\n";
  const auto inside = test::run_gazelab("check " + (dir / "s.yaml").string());
  EXPECT_EQ(inside.exit_code, 0) << inside.output;
  // The corrected continuous-time interval, the paper's wrong lower bound named, and the sampled-data one.
  EXPECT_NE(inside.output.find("-0.7311 < Kc < 1.0168"), std::string::npos) << inside.output;
  EXPECT_NE(inside.output.find("-16.4754"), std::string::npos) << inside.output;
  EXPECT_NE(inside.output.find("-0.7311 < Kc < 0.9845"), std::string::npos) << inside.output;
  EXPECT_EQ(inside.output.find("warning"), std::string::npos) << inside.output;
  // At L = 0.30 s the upper bound moves.
  const auto shorter = test::run_gazelab("check " + (dir / "s.yaml").string() + " --set latency=0.3");
  EXPECT_NE(shorter.output.find("< Kc < 1.5203"), std::string::npos) << shorter.output;
  // Between the sampled and the continuous bound: outside the loop's interval, so a warning.
  const auto outside = test::run_gazelab("check " + (dir / "s.yaml").string() + " --set controller.kc=1.0");
  EXPECT_EQ(outside.exit_code, 0) << outside.output;
  EXPECT_NE(outside.output.find("warning: Kc = 1 lies outside"), std::string::npos) << outside.output;
  // The delay margin at the scenario's Kc: at 1, a dead time up to 0.490 s (the paper's tau_max); at 0.5 any.
  EXPECT_NE(outside.output.find("dead time up to 0.490 s (this scenario's L = 0.480 s)"), std::string::npos)
      << outside.output;
  EXPECT_NE(inside.output.find("at Kc = 0.5 the continuous loop is stable with any dead time"), std::string::npos)
      << inside.output;
}

}  // namespace
}  // namespace gazelab
