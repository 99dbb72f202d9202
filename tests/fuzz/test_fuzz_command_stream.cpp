// A fuzzed command stream through the safety layer and both serial backends: whatever is asked, nothing outside
// a joint's limits reaches the wire, and no Mini SSC data byte is 0xFF.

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

TEST(Fuzz, NoOutOfLimitValueOrSyncByteReachesTheWire) {
  const auto limits = read_urdf_limits(test::head().urdf);
  const std::vector<JointCapabilities> caps = capabilities_of(limits);
  const std::vector<JointCalibration> cal{{"neck_pan", 0, 127, 1, 1 / 0.71},
                                          {"neck_tilt", 1, 127, -1, 1 / 0.17},
                                          {"left_eye_pan", 2, 127, 1, 1 / 0.37},
                                          {"jaw", 3, 20, 1, 4.0}};
  std::vector<std::uint8_t> wire;
  MiniSscBackend backend(std::make_unique<RecordingTransport>(wire), cal, caps);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-20.0, 20.0), dt(0.0, 0.05);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(cal.size()) - 1);
  double now = 0.0;
  SafeActuators safe(
      backend, limits, test::head().joint_names(), {}, [&] { return now; }, {}, std::map<JointName, double>{});
  const double specials[] = {std::nan(""), 1e300, -1e300, INFINITY, -INFINITY, 0.0};
  for (int i = 0; i < 20000; ++i) {
    now += dt(rng);
    std::vector<JointCommand> cmds;
    for (int n = pick(rng); n >= 0; --n) {
      const double v = i % 97 == 0 ? specials[i % 6] : angle(rng);  // radians: far outside every range
      cmds.push_back({cal[static_cast<size_t>(pick(rng))].joint, CommandMode::position, v});
    }
    if (i % 5 == 0)
      safe.tick();
    else
      safe.write(cmds);
  }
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
