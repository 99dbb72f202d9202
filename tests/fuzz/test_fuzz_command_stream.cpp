// A fuzzed command stream through the safety layer: over a backend that clamps nothing, so that the layer alone
// keeps every command inside the joint's limits and speed; and over the Mini SSC backend, where nothing outside the
// limits reaches the wire and no data byte is 0xFF.

#include <gtest/gtest.h>

#include <random>

#include "gazelab/core/units.hpp"
#include "gazelab/hw/safe_actuators.hpp"
#include "gazelab/hw/serial_backends.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

// Keeps every byte written; the bytes are checked afterwards (the pty tests cover the real line).
class RecordingTransport : public ByteTransport {
 public:
  explicit RecordingTransport(std::vector<std::uint8_t>& sink) : sink_(sink) {}
  void write(std::span<const std::uint8_t> b) override { sink_.insert(sink_.end(), b.begin(), b.end()); }
  std::vector<std::uint8_t> read(size_t n, std::chrono::milliseconds) override {
    return std::vector<std::uint8_t>(n, 0);
  }
  std::string describe() const override { return "recording"; }

 private:
  std::vector<std::uint8_t>& sink_;
};

// Takes every command as it comes, clamping nothing (every serial backend clamps again behind the safety layer,
// which would hide the layer's own faults), and keeps each with the time it came.
class PassThrough : public Actuators {
 public:
  PassThrough(std::vector<JointCapabilities> caps, const double& now) : caps_(std::move(caps)), now_(now) {
    for (auto& c : caps_) c.position_mode = true;
  }
  std::vector<JointCapabilities> capabilities() const override { return caps_; }
  void write(const std::vector<JointCommand>& commands) override {
    for (const auto& c : commands) sent.push_back({now_, c});
  }
  std::vector<JointState> read() override { return {}; }
  void stop() override {}
  std::vector<std::pair<double, JointCommand>> sent;

 private:
  std::vector<JointCapabilities> caps_;
  const double& now_;
};

// The stream: 20000 rounds of random joints at random angles (radians, so far outside every range), with NaN,
// +-1e300 and +-inf now and then, at random intervals of up to 50 ms; every fifth round a bare tick.
template <class Write, class Tick>
void fuzz(const std::vector<JointName>& joints, double& now, Write write, Tick tick) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-20.0, 20.0), dt(0.0, 0.05);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(joints.size()) - 1);
  const double specials[] = {std::nan(""), 1e300, -1e300, INFINITY, -INFINITY, 0.0};
  for (int i = 0; i < 20000; ++i) {
    now += dt(rng);
    std::vector<JointCommand> cmds;
    for (int n = pick(rng); n >= 0; --n) {
      const double v = i % 97 == 0 ? specials[i % 6] : angle(rng);
      cmds.push_back({joints[static_cast<size_t>(pick(rng))], CommandMode::position, v});
    }
    if (i % 5 == 0)
      tick();
    else
      write(cmds);
  }
}

// Every command a number inside its joint's range, and no faster from the last one than the joint's speed limit.
::testing::AssertionResult inside_limits_and_speed(const std::vector<std::pair<double, JointCommand>>& sent,
                                                   const std::map<JointName, JointLimits>& limits) {
  if (sent.size() < 3000) return ::testing::AssertionFailure() << "only " << sent.size() << " commands";
  std::map<JointName, std::pair<double, double>> last;  // time, value
  for (const auto& [t, c] : sent) {
    const auto& l = limits.at(c.joint);
    if (!(c.value >= l.lower && c.value <= l.upper))
      return ::testing::AssertionFailure() << c.joint << " sent " << c.value << " rad at " << t << " s, outside ["
                                           << l.lower << ", " << l.upper << "]";
    if (auto p = last.find(c.joint); p != last.end()) {
      const double step = std::abs(c.value - p->second.second), allowed = l.velocity * (t - p->second.first);
      if (step > allowed + 1e-9)
        return ::testing::AssertionFailure() << c.joint << " stepped " << step << " rad in " << t - p->second.first
                                             << " s at " << t << " s: faster than " << l.velocity << " rad/s";
    }
    last[c.joint] = {t, c.value};
  }
  return ::testing::AssertionSuccess();
}

TEST(Fuzz, TheSafetyLayerAloneKeepsEveryCommandInsideTheLimitsAndSpeed) {
  const auto limits = read_urdf_limits(test::head().urdf);
  const std::vector<JointName> joints{"neck_pan", "neck_tilt", "left_eye_pan", "jaw"};
  double now = 0.0;
  PassThrough backend(capabilities_of(limits), now);
  SafeActuators safe(
      backend, limits, test::head().joint_names(), {}, [&] { return now; }, {}, std::map<JointName, double>{});
  fuzz(
      joints, now, [&](const auto& cmds) { safe.write(cmds); }, [&] { safe.tick(); });
  EXPECT_TRUE(inside_limits_and_speed(backend.sent, limits));
}

// The twin: the same stream straight to the backend, without the layer, fails the same check.
TEST(Fuzz, WithoutTheSafetyLayerTheStreamLeavesTheLimits) {
  const auto limits = read_urdf_limits(test::head().urdf);
  const std::vector<JointName> joints{"neck_pan", "neck_tilt", "left_eye_pan", "jaw"};
  double now = 0.0;
  PassThrough backend(capabilities_of(limits), now);
  fuzz(
      joints, now, [&](const auto& cmds) { backend.write(cmds); }, [] {});
  EXPECT_FALSE(inside_limits_and_speed(backend.sent, limits));
}

TEST(Fuzz, NoOutOfLimitValueOrSyncByteReachesTheWire) {
  const auto limits = read_urdf_limits(test::head().urdf);
  const std::vector<JointCapabilities> caps = capabilities_of(limits);
  const std::vector<JointCalibration> cal{{"neck_pan", 0, 127, 1, 1 / 0.71},
                                          {"neck_tilt", 1, 127, -1, 1 / 0.17},
                                          {"left_eye_pan", 2, 127, 1, 1 / 0.37},
                                          {"jaw", 3, 20, 1, 4.0}};
  std::vector<std::uint8_t> wire;
  MiniSscBackend backend(std::make_unique<RecordingTransport>(wire), cal, caps);
  double now = 0.0;
  SafeActuators safe(
      backend, limits, test::head().joint_names(), {}, [&] { return now; }, {}, std::map<JointName, double>{});
  std::vector<JointName> joints;
  for (const auto& c : cal) joints.push_back(c.joint);
  fuzz(
      joints, now, [&](const auto& cmds) { safe.write(cmds); }, [&] { safe.tick(); });
  ASSERT_GT(wire.size(), 3000u);
  ASSERT_EQ(wire.size() % 3, 0u);
  for (size_t k = 0; k < wire.size(); k += 3) {
    ASSERT_EQ(wire[k], 0xFF);
    ASSERT_NE(wire[k + 1], 0xFF);
    ASSERT_NE(wire[k + 2], 0xFF);
    const auto& c = *std::find_if(cal.begin(), cal.end(), [&](const auto& x) { return x.channel == wire[k + 1]; });
    const auto& l = limits.at(c.joint);
    const double q = c.to_joint(wire[k + 2]);
    // Within the joint's limits, up to half a tick of rounding.
    const double half_tick = deg2rad(0.5 / c.per_degree);
    ASSERT_GE(q, l.lower - half_tick) << c.joint;
    ASSERT_LE(q, l.upper + half_tick) << c.joint;
  }
}

}  // namespace
}  // namespace gazelab
