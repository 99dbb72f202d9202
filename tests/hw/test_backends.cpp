// The serial backends over a real pseudo-terminal with the device emulators on its other end; one conformance
// suite for every backend; the safety layer's limits, ramp and watchdog on a test clock.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <tuple>

#include "gazelab/core/units.hpp"
#include "gazelab/hw/safe_actuators.hpp"
#include "gazelab/hw/serial_backends.hpp"
#include "gazelab/hw/urdf_limits.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "gazelab/tools/hardware_tools.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

using namespace std::chrono_literals;

const std::vector<JointName> kEyesAndNeck{"neck_pan", "neck_tilt", "left_eye_pan", "left_eye_tilt"};

std::vector<JointCapabilities> urdf_caps() { return capabilities_of(read_urdf_limits(test::head().urdf)); }

// Table 1 resolutions as ticks per degree around the Mini SSC's centre 127; 10 us per degree on a Maestro.
std::vector<JointCalibration> mini_ssc_calibration() {
  return {{"neck_pan", 0, 127, 1, 1 / 0.71},
          {"neck_tilt", 1, 127, -1, 1 / 0.17},
          {"left_eye_pan", 2, 127, 1, 1 / 0.37},
          {"left_eye_tilt", 9, 127, 1, 1 / 0.28}};  // servo 9: on the second board
}
std::vector<JointCalibration> maestro_calibration() {
  return {{"neck_pan", 0, 1500, 1, 10.0},
          {"neck_tilt", 1, 1500, -1, 10.0},
          {"left_eye_pan", 2, 1500, 1, 10.0, {{-21.4, 1300}, {0, 1500}, {21.4, 1730}}},  // linkage table
          {"left_eye_tilt", 3, 1500, 1, 10.0}};
}

template <typename Pred>
bool eventually(Pred p, std::chrono::milliseconds limit = 1000ms) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (p()) return true;
    std::this_thread::sleep_for(2ms);
  }
  return p();
}

TEST(MiniSscBackend, BytesOverAPtyReachTheEmulator) {
  auto pty = PtyPair::open();
  EmulatorThread board(EmulatorThread::Kind::mini_ssc, std::move(pty.device));
  MiniSscBackend backend(std::move(pty.host), mini_ssc_calibration(), urdf_caps());
  backend.write({{"left_eye_pan", CommandMode::position, deg2rad(3.7)},
                 {"neck_tilt", CommandMode::position, deg2rad(-1.7)},
                 {"left_eye_tilt", CommandMode::position, deg2rad(2.8)}});
  ASSERT_TRUE(eventually([&] { return board.packets() == 3; }));
  EXPECT_EQ(board.mini_ssc_position(2), 137);  // 127 + 3.7 / 0.37
  EXPECT_EQ(board.mini_ssc_position(1), 137);  // direction -1
  EXPECT_EQ(board.mini_ssc_position(9), 137);
}

TEST(MaestroBackend, SetTargetGetPositionAndErrorsOverAPty) {
  auto pty = PtyPair::open();
  EmulatorThread board(EmulatorThread::Kind::maestro, std::move(pty.device));
  MaestroBackend backend(std::move(pty.host), maestro_calibration(), urdf_caps());
  backend.write({{"neck_pan", CommandMode::position, deg2rad(10.0)}});
  ASSERT_TRUE(eventually([&] { return board.maestro_target(0) == 1600 * 4; }));
  const auto states = backend.read();
  EXPECT_NEAR(rad2deg(states[0].position), 10.0, 0.05);
  EXPECT_EQ(backend.errors(), 0);
  // The linkage table: 10.7 deg is halfway between 0 and 21.4 deg -> 1615 us.
  backend.write({{"left_eye_pan", CommandMode::position, deg2rad(10.7)}});
  ASSERT_TRUE(eventually([&] { return board.maestro_target(2) == 1615 * 4; }));
  // Slewing at a set speed: Get Position answers the way there.
  backend.set_speed("neck_pan", 20);  // 20 quarter-us / 10 ms = 50 us/s = 5 deg/s
  backend.write({{"neck_pan", CommandMode::position, deg2rad(-10.0)}});
  double mid = 10.0;
  ASSERT_TRUE(eventually([&] { return (mid = rad2deg(backend.read()[0].position)) < 9.5; }, 3000ms));
  EXPECT_GT(mid, -5.0);  // 20 deg at 5 deg/s takes 4 s: it is on its way, not there
  EXPECT_EQ(board.maestro_target(0), 1400 * 4);
}

TEST(MaestroBackend, PololuFormWithDeviceNumber) {
  auto pty = PtyPair::open();
  EmulatorThread board(EmulatorThread::Kind::maestro, std::move(pty.device), 12);
  MaestroBackend backend(std::move(pty.host), maestro_calibration(), urdf_caps(), 12);
  backend.write({{"neck_tilt", CommandMode::position, deg2rad(5.0)}});
  ASSERT_TRUE(eventually([&] { return board.maestro_target(1) == 1450 * 4; }));
  EXPECT_EQ(backend.errors(), 0);
}

// Angles between ticks, each side of the centre, and at the limits: the board gets the nearest whole step (0.6 of
// a step rounds up, 0.4 down, on either side: truncation would give the step below for +0.6 and the one above for
// -0.4), and a command at or past a limit gets the last step inside it, never the half step past it that
// rounding alone would give.
double urdf_max_deg(const JointName& joint) {
  for (const auto& c : urdf_caps())
    if (c.joint == joint) return rad2deg(c.max_position);
  return std::nan("");
}

TEST(Encoding, MiniSscNearestTickOnEitherSideAndInsideTheLimits) {
  auto pty = PtyPair::open();
  EmulatorThread board(EmulatorThread::Kind::mini_ssc, std::move(pty.device));
  MiniSscBackend backend(std::move(pty.host), mini_ssc_calibration(), urdf_caps());
  // left_eye_pan: servo 2, 0.37 deg a tick; neck_tilt: servo 1, 0.17 deg a tick, turning the other way; neck_pan:
  // servo 0, 0.71 deg a tick.
  const double eye_limit = urdf_max_deg("left_eye_pan");  // 21.4 deg: 127 + 57.84 ticks
  const std::vector<std::tuple<JointName, double, int, int>> cases{
      {"left_eye_pan", 10.6 * 0.37, 2, 138},                                            // 137.6
      {"left_eye_pan", 10.4 * 0.37, 2, 137},                                            // 137.4
      {"left_eye_pan", -10.4 * 0.37, 2, 117},                                           // 116.6
      {"left_eye_pan", -10.6 * 0.37, 2, 116},                                           // 116.4
      {"neck_tilt", 5.6 * 0.17, 1, 121},                                                // 127 - 5.6
      {"neck_tilt", -5.6 * 0.17, 1, 133},                                               // 127 + 5.6
      {"left_eye_pan", 40.0, 2, static_cast<int>(std::floor(127 + eye_limit / 0.37))},  // 184, not 185
      {"left_eye_pan", -40.0, 2, static_cast<int>(std::ceil(127 - eye_limit / 0.37))},  // 70, not 69
      {"neck_pan", 90.0, 0, 253},                                                       // 253.76: not 254
  };
  long sent = 0;
  for (const auto& [joint, deg, servo, expected] : cases) {
    backend.write({{joint, CommandMode::position, deg2rad(deg)}});
    ++sent;
    ASSERT_TRUE(eventually([&] { return board.packets() == sent; }));
    EXPECT_EQ(board.mini_ssc_position(servo), expected) << joint << " at " << deg << " deg";
  }
}

TEST(Encoding, MaestroNearestQuarterMicrosecondAndInsideTheLimits) {
  auto pty = PtyPair::open();
  EmulatorThread board(EmulatorThread::Kind::maestro, std::move(pty.device));
  // neck_pan 10 us a degree (a quarter-microsecond is 0.025 deg); neck_tilt 10.33 the other way, so that its
  // limits (20.1 deg) fall between quarters; left_eye_tilt at 60 us a degree, so that its limit (17.65 deg:
  // 2559 us) lies past the Maestro's widest pulse (2500 us).
  auto cal = maestro_calibration();
  cal[1].per_degree = 10.33;
  cal[3].per_degree = 60.0;
  MaestroBackend backend(std::move(pty.host), cal, urdf_caps());
  const std::vector<std::tuple<JointName, double, int, int>> cases{
      {"neck_pan", 0.04, 0, 6002},        // 1500.4 us = 6001.6 quarters
      {"neck_pan", 0.035, 0, 6001},       // 6001.4
      {"neck_pan", -0.035, 0, 5999},      // 5998.6
      {"neck_pan", -0.04, 0, 5998},       // 5998.4
      {"neck_tilt", 0.035, 1, 5999},      // 1499.64 us = 5998.55 quarters
      {"neck_tilt", 40.0, 1, 5170},       // the limit: 1500 - 10.33 x 20.1 = 1292.37 us = 5169.47: not 5169
      {"neck_tilt", -40.0, 1, 6830},      // 6830.53: not 6831
      {"neck_pan", 90.0, 0, 9600},        // the limit is a whole step: that step
      {"left_eye_tilt", 40.0, 3, 10000},  // the Maestro's widest, 2500 us
  };
  for (const auto& [joint, deg, channel_, expected_] : cases) {
    const int channel = channel_, expected = expected_;  // copies: clang 14 cannot capture a structured binding
    backend.write({{joint, CommandMode::position, deg2rad(deg)}});
    EXPECT_TRUE(eventually([&] { return board.maestro_target(channel) == expected; }))
        << joint << " at " << deg << " deg: " << board.maestro_target(channel);
  }
}

// The conformance suite: the same command sequence, the same joint behaviour within each backend's resolution.
// For the simulator that is where the joint settles; for a board, the angle its decoded pulse stands for.
const std::vector<std::pair<JointName, double>> kSequence{{"left_eye_pan", 12.0},
                                                          {"neck_pan", -30.0},
                                                          {"left_eye_tilt", -9.5},
                                                          {"neck_tilt", 7.25},
                                                          {"left_eye_pan", -40.0 /* beyond the range: clamped */}};

double expected_deg(JointName role, double deg) {
  for (const auto& c : urdf_caps())
    if (c.joint == role) return std::clamp(deg, rad2deg(c.min_position), rad2deg(c.max_position));
  return deg;
}

// What a board decoded (got) for a command of deg, with steps of step: within half a step of it, or, past a limit
// (expected is the limit), inside it and within a step of it (the last step inside). Both in degrees or deg/s.
::testing::AssertionResult decoded_near(double got, double deg, double expected, double step) {
  const double slack = 1e-9 + 0.01 * step;  // Encoding's "a limit within 1% of a step is that step"
  const bool clamped = deg != expected;
  const bool inside = !clamped || (deg > expected ? got <= expected + slack : got >= expected - slack);
  if (inside && std::abs(got - expected) <= (clamped ? step : 0.5 * step) + slack) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << got << " for " << deg << " (expected " << expected
                                       << (clamped ? ", the limit, from inside" : "") << ", step " << step << ")";
}

TEST(Conformance, SimulatedServos) {
  auto world = test::empty_world();
  auto drives = test::drives(*world);
  SimActuators& servos = *drives;
  for (const auto& [role_, deg_] : kSequence) {
    const JointName role = role_;  // copies: clang 14 cannot capture a structured binding
    const double deg = deg_;
    servos.write({{role, CommandMode::position, deg2rad(deg)}});
    const double until = world->time() + 1.0;
    while (world->time() < until) {
      servos.advance();
      world->step();
    }
    const auto& m = servos.servo(role);
    const double tick = rad2deg(m.tick_angle) * 1.1;  // the linkage makes ticks up to 10% larger at the ends
    EXPECT_NEAR(rad2deg(world->joint_position(role)), expected_deg(role, deg), tick) << role;
  }
}

TEST(Conformance, MiniSscOverPty) {
  auto pty = PtyPair::open();
  EmulatorThread board(EmulatorThread::Kind::mini_ssc, std::move(pty.device));
  const auto cal = mini_ssc_calibration();
  MiniSscBackend backend(std::move(pty.host), cal, urdf_caps());
  long sent = 0;
  for (const auto& [role_, deg_] : kSequence) {
    const JointName role = role_;  // copies: clang 14 cannot capture a structured binding
    const double deg = deg_;
    backend.write({{role, CommandMode::position, deg2rad(deg)}});
    ++sent;
    ASSERT_TRUE(eventually([&] { return board.packets() == sent; }));
    const auto& c = *std::find_if(cal.begin(), cal.end(), [&](const auto& x) { return x.joint == role; });
    const double got = rad2deg(c.to_joint(*board.mini_ssc_position(c.channel)));
    EXPECT_TRUE(decoded_near(got, deg, expected_deg(role, deg), 1.0 / c.per_degree)) << role;
  }
}

TEST(Conformance, MaestroOverPty) {
  auto pty = PtyPair::open();
  EmulatorThread board(EmulatorThread::Kind::maestro, std::move(pty.device));
  const auto cal = maestro_calibration();
  MaestroBackend backend(std::move(pty.host), cal, urdf_caps());
  for (const auto& [role_, deg_] : kSequence) {
    const JointName role = role_;  // copies: clang 14 cannot capture a structured binding
    const double deg = deg_;
    backend.write({{role, CommandMode::position, deg2rad(deg)}});
    const auto& c = *std::find_if(cal.begin(), cal.end(), [&](const auto& x) { return x.joint == role; });
    // A quarter-microsecond is the Maestro's resolution (the linkage table makes it up to 10% larger at the ends);
    // the emulator takes a moment to read the line.
    const double step = 1.1 * 0.25 / c.per_degree;
    auto got = [&] { return rad2deg(c.to_joint(board.maestro_position(c.channel) / 4.0)); };
    EXPECT_TRUE(eventually([&] { return decoded_near(got(), deg, expected_deg(role, deg), step); }))
        << role << ": " << decoded_near(got(), deg, expected_deg(role, deg), step).message();
  }
}

// Dynamixel (velocity mode) on the test dc head: its turntable (yaw, 90 deg/s) on ID 1, its tilt (pitch, 300 deg/s) on
// ID 7 turning the other way, 100 ticks off centre, behind a 2:1 gear.
std::filesystem::path dc_urdf() { return std::string(GAZELAB_TEST_DATA) + "/dc_head/dc_head.urdf"; }
std::vector<JointCapabilities> dc_caps() { return capabilities_of(read_urdf_limits(dc_urdf())); }
std::vector<JointCalibration> dynamixel_calibration() {
  return {{.joint = "yaw", .channel = 1, .neutral = 2048, .direction = 1, .per_degree = 4096.0 / 360},
          {.joint = "pitch", .channel = 7, .neutral = 1948, .direction = -1, .per_degree = 2 * 4096.0 / 360}};
}
const JointCalibration& calibration_of(const std::vector<JointCalibration>& cal, const JointName& joint) {
  return *std::find_if(cal.begin(), cal.end(), [&](const auto& x) { return x.joint == joint; });
}

TEST(DynamixelBackend, SetsTheBusUpInVelocityModeOverAPty) {
  auto pty = PtyPair::open();
  EmulatorThread board(std::move(pty.device), dynamixel::Bus({1, 7}));
  DynamixelBackend backend(std::move(pty.host), dynamixel_calibration(), dc_caps(), 1000000);
  for (int id : {1, 7})
    board.with_dynamixel([&](dynamixel::Bus& bus) {
      EXPECT_TRUE(bus.torque(id));
      EXPECT_EQ(bus.operating_mode(id), dynamixel::kVelocityMode);
      EXPECT_EQ(bus.goal_velocity(id), 0);
    });
  EXPECT_EQ(board.packets(), 0);  // setup is Writes, not command rounds
}

// Velocity commands: what the emulator decodes is the rate sent, within half a unit of 0.229 rpm (through the
// joint's gear); beyond the URDF's velocity limit they are clamped. Reading back: the encoder values the emulator
// is given come back in joint units.
const std::vector<std::pair<JointName, double>> kRates{
    {"yaw", 12.3}, {"pitch", -47.9}, {"yaw", -250.0 /* beyond 90 deg/s: clamped */}, {"pitch", 0.4}, {"yaw", 0.0}};

double expected_rate_deg(const JointName& joint, double deg_s) {
  for (const auto& c : dc_caps())
    if (c.joint == joint) return std::clamp(deg_s, -rad2deg(c.max_velocity), rad2deg(c.max_velocity));
  return deg_s;
}

TEST(Conformance, DynamixelOverPty) {
  auto pty = PtyPair::open();
  EmulatorThread board(std::move(pty.device), dynamixel::Bus({1, 7}));
  const auto cal = dynamixel_calibration();
  DynamixelBackend backend(std::move(pty.host), cal, dc_caps(), 1000000);
  long sent = 0;
  for (const auto& [joint, deg_s] : kRates) {
    backend.write({{joint, CommandMode::velocity, deg2rad(deg_s)}});
    ++sent;
    ASSERT_TRUE(eventually([&] { return board.packets() == sent; }));
    const auto& c = calibration_of(cal, joint);
    const auto decoded = board.decoded_command(c);
    ASSERT_TRUE(decoded.has_value()) << joint;
    EXPECT_EQ(decoded->mode, CommandMode::velocity);
    const double unit_deg_s = dynamixel::kTicksPerSecondPerUnit / c.per_degree;
    EXPECT_TRUE(decoded_near(rad2deg(decoded->value), deg_s, expected_rate_deg(joint, deg_s), unit_deg_s)) << joint;
  }
  // Readback through the same calibration, to one encoder tick and one velocity unit.
  board.report_state(calibration_of(cal, "yaw"), deg2rad(-33.3), deg2rad(17.0));
  board.report_state(calibration_of(cal, "pitch"), deg2rad(12.34), deg2rad(-5.5));
  const auto states = backend.read();
  ASSERT_EQ(states.size(), 2u);
  for (const auto& [joint_, q, qd] : {std::tuple{"yaw", -33.3, 17.0}, std::tuple{"pitch", 12.34, -5.5}}) {
    const std::string joint = joint_;  // a copy: clang 14 cannot capture a structured binding
    const auto it = std::find_if(states.begin(), states.end(), [&](const auto& s) { return s.joint == joint; });
    ASSERT_NE(it, states.end());
    const auto& c = calibration_of(cal, joint);
    EXPECT_NEAR(rad2deg(it->position), q, 0.5 / c.per_degree + 1e-9) << joint;
    EXPECT_NEAR(rad2deg(it->velocity), qd, 0.5 * dynamixel::kTicksPerSecondPerUnit / c.per_degree + 1e-9) << joint;
  }
}

// Goal Velocity (0.229 rpm units through each joint's gear): the nearest unit on either side, and a rate at or past
// the URDF's velocity limit gets the last unit inside it (yaw: 90 deg/s is 65.5 units; 66 would be 90.7 deg/s).
TEST(Encoding, DynamixelNearestVelocityUnitAndInsideTheLimit) {
  auto pty = PtyPair::open();
  EmulatorThread board(std::move(pty.device), dynamixel::Bus({1, 7}));
  const auto cal = dynamixel_calibration();
  DynamixelBackend backend(std::move(pty.host), cal, dc_caps(), 1000000);
  const double yaw_unit = dynamixel::kTicksPerSecondPerUnit / calibration_of(cal, "yaw").per_degree;      // deg/s
  const double pitch_unit = dynamixel::kTicksPerSecondPerUnit / calibration_of(cal, "pitch").per_degree;  // deg/s
  const std::vector<std::tuple<JointName, double, int, int>> cases{
      {"yaw", 10.6 * yaw_unit, 1, 11},
      {"yaw", 10.4 * yaw_unit, 1, 10},
      {"yaw", -10.6 * yaw_unit, 1, -11},
      {"yaw", -10.4 * yaw_unit, 1, -10},
      {"pitch", 10.6 * pitch_unit, 7, -11},  // pitch turns the other way
      {"yaw", 250.0, 1, 65},
      {"yaw", -250.0, 1, -65},
  };
  long sent = 0;
  for (const auto& [joint, deg_s, id, expected] : cases) {
    backend.write({{joint, CommandMode::velocity, deg2rad(deg_s)}});
    ++sent;
    ASSERT_TRUE(eventually([&] { return board.packets() == sent; }));
    EXPECT_EQ(board.dynamixel_goal_velocity(id), expected) << joint << " at " << deg_s << " deg/s";
  }
}

TEST(Conformance, DynamixelEmulatorTurnsAtTheRateWhereNothingReportsItsEncoders) {
  auto pty = PtyPair::open();
  EmulatorThread board(std::move(pty.device), dynamixel::Bus({1, 7}));
  // No watchdog: 200 ms without a packet would stop it (below).
  DynamixelBackend backend(std::move(pty.host), dynamixel_calibration(), dc_caps(), 1000000, 0ms, 0ms);
  const double start = rad2deg(backend.read()[0].position);
  backend.write({{"yaw", CommandMode::velocity, deg2rad(60.0)}});
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(200ms);
  const auto s = backend.read();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NEAR(rad2deg(s[0].velocity), 60.0, 0.7);
  EXPECT_GT(rad2deg(s[0].position) - start, 60.0 * 0.15);
  EXPECT_LT(rad2deg(s[0].position) - start, 60.0 * (elapsed + 0.05));
  backend.stop();
  ASSERT_TRUE(eventually([&] { return board.dynamixel_goal_velocity(1) == 0; }));
}

TEST(Conformance, ADynamixelThatHearsNothingForItsWatchdogStopsByItself) {
  // The twin of the test above, with the backend's default Bus Watchdog (100 ms): the host falls silent for 300 ms
  // (a dead program, a pulled cable) and the servo stops by itself after 100 ms, where the one above turns on.
  auto pty = PtyPair::open();
  EmulatorThread board(std::move(pty.device), dynamixel::Bus({1, 7}));
  DynamixelBackend backend(std::move(pty.host), dynamixel_calibration(), dc_caps(), 1000000);
  const double start = rad2deg(backend.read()[0].position);
  backend.write({{"yaw", CommandMode::velocity, deg2rad(60.0)}});
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(board.with_dynamixel([](dynamixel::Bus& bus) { return bus.watchdog_tripped(1); }));
  const auto s = backend.read();
  EXPECT_EQ(s[0].velocity, 0.0);
  EXPECT_LT(rad2deg(s[0].position) - start, 60.0 * 0.2);  // about 0.1 s of turning, not 0.3
  // A servo in the watchdog's error takes no goal; after a stop the backend clears it before the next one.
  backend.stop();
  backend.write({{"yaw", CommandMode::velocity, deg2rad(30.0)}});
  ASSERT_TRUE(eventually([&] { return board.dynamixel_goal_velocity(1).value_or(0) != 0; }));
  EXPECT_FALSE(board.with_dynamixel([](dynamixel::Bus& bus) { return bus.watchdog_tripped(1); }));
}

TEST(SerialBackends, DynamixelSilenceAndAPulledLineNameThePort) {
  {
    // A line that nobody answers: the first setup Write times out, three times (30, 60 and 120 ms).
    auto pty = PtyPair::open();
    try {
      DynamixelBackend backend(std::move(pty.host), dynamixel_calibration(), dc_caps(), 1000000, 30ms);
      FAIL() << "expected a TransportError";
    } catch (const TransportError& e) {
      EXPECT_NE(std::string(e.what()).find(pty.host_name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("no answer from ID 1 within 120 ms (3 tries)"), std::string::npos)
          << e.what();
    }
  }
  auto pty = PtyPair::open();
  auto board = std::make_unique<EmulatorThread>(std::move(pty.device), dynamixel::Bus({1, 7}));
  DynamixelBackend backend(std::move(pty.host), dynamixel_calibration(), dc_caps(), 1000000);
  board.reset();  // the bus is unplugged
  try {
    backend.read();
    FAIL() << "expected a TransportError";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find(pty.host_name), std::string::npos) << e.what();
  }
}

TEST(SafeActuators, RatesOnADynamixelBusGoToZeroWhenCommandsGoStale) {
  auto pty = PtyPair::open();
  EmulatorThread board(std::move(pty.device), dynamixel::Bus({1, 7}));
  DynamixelBackend backend(std::move(pty.host), dynamixel_calibration(), dc_caps(), 1000000);
  double now = 0.0;
  const auto head = load_head(std::string(GAZELAB_TEST_DATA) + "/dc_head");
  SafeActuators safe(backend, read_urdf_limits(dc_urdf()), head.joint_names(), {"yaw"}, [&] { return now; });
  safe.write({{"yaw", CommandMode::velocity, deg2rad(40.0)}});
  ASSERT_TRUE(eventually([&] { return board.dynamixel_goal_velocity(1) == 29; }));         // 40 / 1.374 = 29.1
  EXPECT_THROW(safe.write({{"yaw", CommandMode::position, 0.2}}), std::invalid_argument);  // velocity mode only
  now = 0.2;                                                                               // no command for 200 ms
  safe.tick();
  EXPECT_TRUE(safe.stopped());
  ASSERT_TRUE(eventually([&] { return board.dynamixel_goal_velocity(1) == 0; }));
  safe.write({{"pitch", CommandMode::velocity, deg2rad(-30.0)}});
  safe.rest();  // velocity joints rest at zero rate
  ASSERT_TRUE(eventually([&] { return board.packets() == backend.packets_sent(); }));
  EXPECT_EQ(board.dynamixel_goal_velocity(7), 0);
}

TEST(DynamixelRig, AnEmulatedRigConnectsAndTheShippedRigsMapFiveIds) {
  const Rig rig = load_rig(std::string(GAZELAB_TEST_DATA) + "/dynamixel_dc_head.yaml");
  EXPECT_EQ(rig.actuators.type, "dynamixel");
  EXPECT_TRUE(rig.actuators.drives_simulation());
  SerialConnection c = connect_rig(rig, dc_urdf());
  ASSERT_TRUE(c.board);
  EXPECT_EQ(c.board->kind(), EmulatorThread::Kind::dynamixel);
  c.backend->write({{"yaw", CommandMode::velocity, deg2rad(-20.0)}});
  ASSERT_TRUE(eventually([&] { return c.board->packets() == 1; }));
  const auto decoded = c.board->decoded_command(rig.actuators.joints[0]);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_NEAR(rad2deg(decoded->value), -20.0, 0.7);
  for (const char* file : {"rigs/babybot_emulated.yaml", "rigs/babybot_dynamixel.yaml"}) {
    SCOPED_TRACE(file);
    const Rig r = load_rig(data_dir() / file);
    EXPECT_EQ(r.actuators.type, "dynamixel");
    EXPECT_EQ(r.actuators.baud, 1000000);
    ASSERT_EQ(r.actuators.joints.size(), 5u);
    for (size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(r.actuators.joints[i].channel, static_cast<int>(i) + 1);
      EXPECT_EQ(r.actuators.joints[i].neutral, 2048);
    }
  }
  EXPECT_TRUE(load_rig(data_dir() / "rigs/babybot_emulated.yaml").actuators.emulated());
}

TEST(SerialBackends, ClosedPtyGivesAClearError) {
  auto pty = PtyPair::open();
  MaestroBackend backend(std::move(pty.host), maestro_calibration(), urdf_caps());
  pty.device.reset();  // the board is unplugged
  try {
    backend.read();
    FAIL() << "expected a TransportError";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find(pty.host_name), std::string::npos) << e.what();
  }
}

TEST(SerialBackends, RealSerialPortErrorsNameThePort) {
  try {
    open_serial_port("/dev/ttyGAZELAB_NONE", 9600);
    FAIL();
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/ttyGAZELAB_NONE"), std::string::npos);
  }
}

// The safety layer on a test clock, over the Mini SSC backend on a pty: what each test asserts is what the board
// decoded from the wire, not what the layer says it sent.
struct SafetyRig {
  double now = 0.0;
  PtyPair pty = PtyPair::open();
  std::unique_ptr<EmulatorThread> board;
  std::unique_ptr<MiniSscBackend> backend;
  std::unique_ptr<SafeActuators> safe;
  explicit SafetyRig(SafetyOptions options = {}) {
    board = std::make_unique<EmulatorThread>(EmulatorThread::Kind::mini_ssc, std::move(pty.device));
    backend = std::make_unique<MiniSscBackend>(std::move(pty.host), mini_ssc_calibration(), urdf_caps());
    std::map<JointName, double> assumed{{"neck_pan", deg2rad(5.0)}};
    safe = std::make_unique<SafeActuators>(
        *backend, read_urdf_limits(test::head().urdf), test::head().joint_names(), kEyesAndNeck, [this] { return now; },
        options, assumed);
  }
  // The angle (deg) the board now holds for a joint, once every packet the backend wrote has been decoded.
  double on_board(const JointName& joint) {
    EXPECT_TRUE(eventually([&] { return board->packets() == backend->packets_sent(); }));
    const auto cal = mini_ssc_calibration();
    const auto& c = *std::find_if(cal.begin(), cal.end(), [&](const auto& x) { return x.joint == joint; });
    const auto position = board->mini_ssc_position(c.channel);
    return position ? rad2deg(c.to_joint(*position)) : std::nan("");
  }
};

TEST(SafeActuators, RampsFromTheAssumedPoseAtTheVelocityLimit) {
  SafetyRig rig;
  rig.safe->write({{"neck_pan", CommandMode::position, deg2rad(60.0)}});
  const double tick = 0.71;                              // deg, neck_pan's on this board
  EXPECT_NEAR(rig.on_board("neck_pan"), 5.0, tick / 2);  // no jump at t = 0
  const double vmax = rad2deg(read_urdf_limits(test::head().urdf).at("neck_pan").velocity);
  for (int k = 1; k <= 10; ++k) {
    rig.now = 0.02 * k;
    rig.safe->write({{"neck_pan", CommandMode::position, deg2rad(60.0)}});
    EXPECT_NEAR(rig.on_board("neck_pan"), std::min(60.0, 5.0 + vmax * rig.now), tick / 2) << "at " << rig.now << " s";
  }
}

TEST(SafeActuators, ClampsToTheUrdfLimits) {
  SafetyRig rig;
  for (int k = 1; k <= 200; ++k) {
    rig.now = 0.02 * k;
    rig.safe->write(
        {{"left_eye_pan", CommandMode::position, deg2rad(80.0)}, {"neck_tilt", CommandMode::position, -3.0}});
  }
  // At the limits, the last tick inside each (0.37 and 0.17 deg ticks): 21.4 and -20.1 deg in the URDF.
  const double eye = rig.on_board("left_eye_pan"), tilt = rig.on_board("neck_tilt");
  EXPECT_LE(eye, 21.4 + 1e-4);
  EXPECT_GT(eye, 21.4 - 0.37);
  EXPECT_GE(tilt, -20.1 - 1e-4);
  EXPECT_LT(tilt, -20.1 + 0.17);
}

// Commands for 200 ms towards 80 deg, then none: when (after the last command) the board stopped receiving, and
// whether its position changed after that. The watchdog is the layer's stale_after.
struct AfterTheLastCommand {
  double last_packet_after = -1.0;  // s after the last command, the last packet the board decoded
  double moved_after_stop = 0.0;    // deg the board's position changed once the layer said stopped (or 100 ms on)
};
AfterTheLastCommand silence(SafetyOptions options) {
  SafetyRig rig(options);
  for (int k = 1; k <= 10; ++k) {
    rig.now = 0.02 * k;
    rig.safe->write({{"neck_pan", CommandMode::position, deg2rad(80.0)}});
  }
  const double last_command = rig.now;
  AfterTheLastCommand out;
  long packets = rig.board->packets();
  double held = std::nan("");
  for (int k = 1; k <= 30; ++k) {
    rig.now = last_command + 0.01 * k;
    rig.safe->tick();
    const double at = rig.on_board("neck_pan");
    if (rig.board->packets() != packets) out.last_packet_after = rig.now - last_command;
    packets = rig.board->packets();
    if (std::isnan(held) && (rig.safe->stopped() || rig.now - last_command >= 0.1 - 1e-9)) held = at;
    if (!std::isnan(held)) out.moved_after_stop = std::max(out.moved_after_stop, std::abs(at - held));
  }
  return out;
}

// The board hears nothing later than 100 ms after the last command, and its servo stays where it was then.
bool stops_within_100ms(const AfterTheLastCommand& a) {
  return a.last_packet_after <= 0.1 + 1e-9 && a.moved_after_stop == 0.0;
}

TEST(SafeActuators, WatchdogStopsMotionWithin100msOfTheLastCommand) {
  const AfterTheLastCommand a = silence({});
  EXPECT_TRUE(stops_within_100ms(a)) << "last packet " << a.last_packet_after << " s after, moved "
                                     << a.moved_after_stop << " deg after the stop";
}

// The twin: with the watchdog off (commands never go stale) the layer keeps ramping towards 80 deg on the wire.
TEST(SafeActuators, WithoutTheWatchdogTheBoardKeepsMoving) {
  const AfterTheLastCommand a = silence({.stale_after = 1e9, .rest = {}});
  EXPECT_FALSE(stops_within_100ms(a));
  EXPECT_GT(a.moved_after_stop, 10.0);
}

TEST(SafeActuators, RefusesRigsThatDoNotFitTheHeadOrTheController) {
  auto pty = PtyPair::open();
  MiniSscBackend backend(std::move(pty.host), mini_ssc_calibration(), urdf_caps());
  const auto limits = read_urdf_limits(test::head().urdf);
  auto clock = [] { return 0.0; };
  // The controller needs the right eye, which this rig does not map.
  EXPECT_THROW(SafeActuators(backend, limits, test::head().joint_names(), {"right_eye_pan"}, clock, {},
                             std::map<JointName, double>{}),
               std::invalid_argument);
  // A head without eyes cannot take a rig that maps them.
  EXPECT_THROW(SafeActuators(backend, limits, {"neck_pan", "neck_tilt"}, {}, clock, {}, std::map<JointName, double>{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace gazelab
