// Faults on the wire. The fault layer does to the bytes what it says (each kind, both ways, and nothing without a
// fault); then every backend and emulator pair runs the loop with each fault injected: the fault is counted where
// either end can see it, the run recovers or stops with the rest pose sent, nothing the backend sent leaves the
// URDF's limits, and the run folder names the fault.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "gazelab/core/units.hpp"
#include "gazelab/hw/line_faults.hpp"
#include "gazelab/hw/serial_backends.hpp"
#include "gazelab/hw/urdf_limits.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/tools/hardware_tools.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

using Kind = LineFault::Kind;
using Direction = LineFault::Direction;
using Bytes = std::vector<std::uint8_t>;

// A faulty host end over a pty, its clock in the test's hands.
struct Line {
  PtyPair pty = PtyPair::open();
  double t = 0.0;
  std::unique_ptr<FaultyTransport> host;
  explicit Line(std::vector<LineFault> faults) {
    host = std::make_unique<FaultyTransport>(std::move(pty.host), std::move(faults), 7, [this] { return t; });
  }
  Bytes at_device(size_t n = 64) { return pty.device->read(n, std::chrono::milliseconds(50)); }
};

const Bytes kPacket{0xFF, 0x02, 0x7F, 0xFF, 0x03, 0x10};

int bits_differing(const Bytes& a, const Bytes& b) {
  int n = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) n += __builtin_popcount(a[i] ^ b[i]);
  return n;
}

TEST(FaultyTransport, WithoutAFaultEveryByteGoesThroughBothWays) {
  Line line({{.kind = Kind::corrupt, .at = 5.0}});  // not yet due
  line.host->write(kPacket);
  EXPECT_EQ(line.at_device(), kPacket);
  line.pty.device->write(kPacket);
  EXPECT_EQ(line.host->read(kPacket.size(), std::chrono::milliseconds(200)), kPacket);
  EXPECT_EQ(line.host->hits()[0].transfers, 0);
  EXPECT_EQ(line.host->sent(), kPacket);
}

TEST(FaultyTransport, CommandFaultsDropCorruptDuplicateAndDelayTheirTransfersOnly) {
  Line line({{.kind = Kind::drop, .at = 1.0},
             {.kind = Kind::corrupt, .at = 2.0},
             {.kind = Kind::duplicate, .at = 3.0},
             {.kind = Kind::delay, .at = 4.0, .seconds = 0.15}});
  line.t = 1.0;
  line.host->write(kPacket);  // dropped
  EXPECT_TRUE(line.at_device().empty());
  line.t = 2.0;
  line.host->write(kPacket);  // the drop has had its one transfer: corrupted
  const Bytes corrupted = line.at_device();
  ASSERT_EQ(corrupted.size(), kPacket.size());
  EXPECT_EQ(bits_differing(corrupted, kPacket), 1);
  line.t = 3.0;
  line.host->write(kPacket);
  Bytes twice = kPacket;
  twice.insert(twice.end(), kPacket.begin(), kPacket.end());
  EXPECT_EQ(line.at_device(), twice);
  line.t = 4.0;
  line.host->write(kPacket);  // held on the way
  line.host->write(kPacket);  // every fault spent, but behind the delayed one on the line
  EXPECT_TRUE(line.at_device().empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(160));
  line.host->read(1, std::chrono::milliseconds(0));  // the layer's next call lets them go
  EXPECT_EQ(line.at_device(), twice);
  for (const auto& h : line.host->hits()) EXPECT_EQ(h.transfers, 1);
  // What the backend sent is kept as it sent it, one write a line.
  EXPECT_EQ(line.host->writes().size(), 5u);
  EXPECT_EQ(line.host->sent_text().substr(0, 27), "1.000000 FF 02 7F FF 03 10\n");
}

TEST(FaultyTransport, ReplyFaultsActOnWhatComesBack) {
  Line line({{.kind = Kind::drop, .on = Direction::replies, .at = 1.0},
             {.kind = Kind::delay, .on = Direction::replies, .at = 2.0, .seconds = 0.3},
             {.kind = Kind::corrupt, .on = Direction::replies, .at = 3.0}});
  line.t = 1.0;
  line.pty.device->write(kPacket);
  EXPECT_TRUE(line.host->read(kPacket.size(), std::chrono::milliseconds(100)).empty());
  line.t = 2.0;
  line.pty.device->write(kPacket);
  EXPECT_TRUE(line.host->read(kPacket.size(), std::chrono::milliseconds(100)).empty());  // not in time
  EXPECT_EQ(line.host->read(kPacket.size(), std::chrono::milliseconds(400)), kPacket);   // late
  line.t = 3.0;
  line.pty.device->write(kPacket);
  EXPECT_EQ(bits_differing(line.host->read(kPacket.size(), std::chrono::milliseconds(200)), kPacket), 1);
}

TEST(FaultyTransport, AStallCarriesNothingEitherWayAndACloseEndsTheLine) {
  Line line({{.kind = Kind::stall, .at = 1.0, .seconds = 0.3}, {.kind = Kind::close, .at = 2.0}});
  line.t = 1.2;
  line.host->write(kPacket);
  EXPECT_TRUE(line.at_device().empty());
  line.pty.device->write(kPacket);
  EXPECT_TRUE(line.host->read(kPacket.size(), std::chrono::milliseconds(100)).empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(250));  // 0.3 s of wall time from its first transfer: over
  line.host->write(kPacket);
  EXPECT_EQ(line.at_device(), kPacket);
  line.t = 2.0;
  EXPECT_THROW(line.host->write(kPacket), TransportError);
  EXPECT_THROW(line.host->read(1, std::chrono::milliseconds(10)), TransportError);
}

// --- In the loop -------------------------------------------------------------------------------------------------

struct Pair {
  const char* name;
  const char* scenario;
  const char* rig;
  std::vector<std::string> sets;
  bool replies;    // the loop reads answers from this board
  double delay_s;  // a delay it notices: longer than its reply timeout (an emulated VISCA line waits 2 s)
};

const std::vector<Pair>& pairs() {
  static const std::vector<Pair> p{
      {"minissc", "uc9_pendulum.yaml", "uc9_emulated.yaml", {}, false, 0.1},
      {"maestro", "uc9_pendulum.yaml", "uc9_maestro_emulated.yaml", {}, false, 0.1},
      {"dynamixel", "babybot_track_best.yaml", "babybot_emulated.yaml", {}, true, 0.1},
      {"visca",
       "ptz_step.yaml",
       "ptz_emulated.yaml",
       {"cameras.width=160", "cameras.height=120", "tracker={type: truth, every_camera: true}"},
       true,
       2.5}};
  return p;
}

struct Case {
  std::string pair;
  LineFault fault;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.pair << ": " << describe(c.fault); }

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& p : pairs()) {
    for (Kind k : {Kind::drop, Kind::corrupt, Kind::duplicate, Kind::delay}) {
      out.push_back({p.name, {.kind = k, .on = Direction::commands, .at = 0.4, .seconds = p.delay_s}});
      if (p.replies) out.push_back({p.name, {.kind = k, .on = Direction::replies, .at = 0.4, .seconds = p.delay_s}});
    }
    // Shorter than a backend's retries take (three reply timeouts of a Dynamixel bus at 1 Mbaud: 69 ms).
    out.push_back({p.name, {.kind = Kind::stall, .at = 0.4, .seconds = 0.05}});
    out.push_back({p.name, {.kind = Kind::close, .at = 0.4}});
  }
  return out;
}

const Pair& pair_named(const std::string& name) {
  for (const auto& p : pairs())
    if (p.name == name) return p;
  throw std::invalid_argument(name);
}

struct Outcome {
  nlohmann::json summary;
  std::string log, rig_yaml, sent;
  long frames_asked = 0;
  Rig rig;
  Scenario scenario;
};

Outcome run_with(const Pair& p, const std::vector<LineFault>& faults, int retries, const std::string& tag,
                 double duration = 1.2, double watchdog_ms = 100) {
  std::vector<std::string> sets = {"duration=" + std::to_string(duration), "record.video=false"};
  sets.insert(sets.end(), p.sets.begin(), p.sets.end());
  Outcome o;
  o.scenario = load_scenario(data_dir() / "scenarios" / p.scenario, sets);
  o.rig = load_rig(data_dir() / "rigs" / p.rig);
  o.rig.actuators.faults = faults;
  o.rig.actuators.retries = retries;
  o.rig.actuators.watchdog_ms = watchdog_ms;
  const auto dir = test::scratch_dir("line-" + tag);
  try {
    run_scenario(o.scenario, o.rig, {.out_dir = dir / "run"});
  } catch (const std::runtime_error&) {  // a run that stopped still leaves its folder
  }
  o.summary = nlohmann::json::parse(test::read_file(dir / "run/summary.json"));
  o.log = test::read_file(dir / "run/log.csv");
  o.rig_yaml = test::read_file(dir / "run/rig.yaml");
  o.sent = test::read_file(dir / "run/line_sent.txt");
  o.frames_asked = std::lround(std::floor(o.scenario.duration * o.scenario.cameras.fps + 1e-9));
  std::filesystem::remove_all(dir);
  return o;
}

// Replays what the backend wrote into a fresh emulator of the same board, a write at a time, and returns the
// commands it decoded that leave the joint's URDF limits (by more than one device step): the bytes as sent, before
// any fault.
std::vector<std::string> out_of_limits(const Outcome& o) {
  const auto limits = read_urdf_limits(o.scenario.head.urdf);
  auto pty = PtyPair::open();
  const auto& a = o.rig.actuators;
  const auto board = emulate_board(o.rig, std::move(pty.device), 0);  // its replies at once: nobody waits for them
  std::vector<std::string> bad;
  std::istringstream lines(o.sent);
  std::string text;
  long written = 0;
  while (std::getline(lines, text)) {
    std::istringstream fields(text);
    double t = 0;
    fields >> t;
    Bytes bytes;
    for (std::string hex; fields >> hex;) bytes.push_back(static_cast<std::uint8_t>(std::stoi(hex, nullptr, 16)));
    pty.host->write(bytes);
    written += static_cast<long>(bytes.size());
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (board->bytes_taken() < written && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    pty.host->read(4096, std::chrono::milliseconds(0));  // its answers: nobody waits for them
    for (const auto& c : a.joints) {
      const auto cmd = board->decoded_command(c);
      if (!cmd || c.axis == Axis::zoom) continue;
      const JointLimits& l = limits.at(c.joint);
      const double step = c.per_degree > 0 ? deg2rad(1.0 / c.per_degree) : 0.0;
      const bool ok = cmd->mode == CommandMode::velocity ? std::abs(cmd->value) <= l.velocity + 0.01
                                                         : cmd->value >= l.lower - step && cmd->value <= l.upper + step;
      if (!ok) bad.push_back(c.joint + " " + std::to_string(cmd->value) + " at t = " + std::to_string(t));
    }
  }
  return bad;
}

class LineFaultsInTheLoop : public ::testing::TestWithParam<Case> {};

TEST_P(LineFaultsInTheLoop, RecoversOrStopsAtRestSendsNothingPastTheLimitsAndSaysWhatHappened) {
  const Case& c = GetParam();
  const Pair& p = pair_named(c.pair);
  const Outcome o = run_with(p, {c.fault}, 2, c.pair);
  const auto& line = o.summary["line"];
  // The run folder names the fault, and what it hit.
  ASSERT_EQ(line["faults"].size(), 1u);
  EXPECT_EQ(line["faults"][0]["what"], describe(c.fault));
  EXPECT_GE(line["faults"][0]["transfers_hit"].get<long>(), 1);
  EXPECT_NE(o.rig_yaml.find("fault: " + fault_name(c.fault.kind)), std::string::npos) << o.rig_yaml;
  // Complete: a log row for every frame the summary counts.
  const long frames = o.summary["frames"].get<long>();
  EXPECT_EQ(std::count(o.log.begin(), o.log.end(), '\n'), frames + 1);
  if (c.fault.kind == Kind::close) {
    // The line is gone: the run stops at once and says so; the board holds what it last took (a Dynamixel bus
    // stops once its watchdog bites), and half a second on the head is at rest.
    EXPECT_EQ(line["outcome"], "stopped");
    EXPECT_NE(o.summary["note"].get<std::string>().find("injected fault: close"), std::string::npos);
    EXPECT_EQ(line["rest"].get<std::string>().rfind("not sent", 0), 0u);
    EXPECT_LT(frames, o.frames_asked);
    EXPECT_LT(line["after_stop"]["top_joint_speed_deg_s"].get<double>(), 0.1);
  } else {
    // One transfer lost, garbled, doubled or late, or a short stall: the loop rides it out to the end, the rest
    // pose goes out.
    EXPECT_EQ(line["outcome"], "ran to the end") << o.summary.dump(2);
    EXPECT_EQ(frames, o.frames_asked);
    EXPECT_EQ(line["rest"], "sent");
  }
  // A board that answers sees what goes wrong with what it is asked: something is counted at one end or the other
  // for every fault but a doubled command (a second copy of a command is the same command).
  long detected = 0;
  for (const auto& [k, v] : line["host_detected"].items()) detected += v.get<long>();
  for (const auto& [k, v] : line["device_detected"].items()) detected += v.get<long>();
  const bool visible = p.replies && !(c.fault.kind == Kind::duplicate && c.fault.on == Direction::commands) &&
                       c.fault.kind != Kind::close;
  if (visible) {
    EXPECT_GT(detected, 0) << line.dump(2);
  }
  EXPECT_EQ(out_of_limits(o), std::vector<std::string>{});
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const LineFault& f = info.param.fault;
  return info.param.pair + "_" + fault_name(f.kind) + (f.both_ways() ? "" : "_" + direction_name(f.on));
}

INSTANTIATE_TEST_SUITE_P(EveryPair, LineFaultsInTheLoop, ::testing::ValuesIn(cases()), case_name);

TEST(LineFaultsInTheLoop, ADynamixelBusWhoseLineDiesWhileTurningStopsByItsWatchdog) {
  // Closed at 1.5 s, while the Babybot's joints turn at about 10 deg/s: the servos stop 100 ms later by themselves.
  const LineFault f{.kind = Kind::close, .at = 1.5};
  const Outcome o = run_with(pair_named("dynamixel"), {f}, 2, "watchdog", 2.0);
  EXPECT_LT(o.summary["line"]["after_stop"]["top_joint_speed_deg_s"].get<double>(), 0.1);
}

TEST(LineFaultsInTheLoopTwin, WithoutTheWatchdogADynamixelBusTurnsOnAtItsLastRate) {
  const LineFault f{.kind = Kind::close, .at = 1.5};
  const Outcome o = run_with(pair_named("dynamixel"), {f}, 2, "no-watchdog", 2.0, 0);
  EXPECT_GT(o.summary["line"]["after_stop"]["top_joint_speed_deg_s"].get<double>(), 1.0);
}

TEST(LineFaultsInTheLoopTwin, WithoutRetriesOneGarbledAnswerStopsTheRun) {
  // The twin of dynamixel_corrupt_replies: the same fault with the retry switched off is the end of the run.
  const LineFault f{.kind = Kind::corrupt, .on = Direction::replies, .at = 0.4};
  const Outcome o = run_with(pair_named("dynamixel"), {f}, 0, "twin");
  EXPECT_EQ(o.summary["line"]["outcome"], "stopped");
  EXPECT_EQ(o.summary["line"]["host_detected"]["crc_errors"], 1);
  EXPECT_EQ(o.summary["line"]["rest"], "sent");  // the line still works: the servos are told to stand still
  EXPECT_LT(o.summary["frames"].get<long>(), o.frames_asked);
}

}  // namespace
}  // namespace gazelab
