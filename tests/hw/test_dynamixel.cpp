// Dynamixel Protocol 2.0 bytes against ../shared/reference/hardware-protocols.md: its worked examples byte for byte,
// and packets built from them (their CRCs computed by a second, table-driven CRC-16 that reproduces the
// reference's three vectors); the decoder on split, corrupted and garbage-laden streams; the emulated bus; and the
// velocity backend over an in-memory line to that bus (no threads, so every byte is checked in order).

#include <gtest/gtest.h>

#include <deque>
#include <functional>

#include "gazelab/core/units.hpp"
#include "gazelab/hw/dynamixel.hpp"
#include "gazelab/hw/serial_backends.hpp"
#include "gazelab/hw/urdf_limits.hpp"

namespace gazelab {
namespace {

using dynamixel::Bytes;
namespace dxl = dynamixel;

TEST(Dynamixel, ReferenceVectorsByteExact) {
  EXPECT_EQ(dxl::ping(1), (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E}));
  EXPECT_EQ(dxl::write(1, dxl::kGoalPosition, dxl::le32(512)),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x09, 0x00, 0x03, 0x74, 0x00, 0x00, 0x02, 0x00, 0x00, 0xCA, 0x89}));
  EXPECT_EQ(dxl::read(1, dxl::kPresentPosition, 4),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x02, 0x84, 0x00, 0x04, 0x00, 0x1D, 0x15}));
  // The CRC alone: over everything from the first FF to the last parameter.
  const Bytes ping_body{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01};
  EXPECT_EQ(dxl::crc16(ping_body), 0x4E19);
}

TEST(Dynamixel, SyncWriteOfGoalVelocityForTwoIdsInOnePacket) {
  // Goal Velocity (104 = 0x68), 4 bytes: ID 1 at +15 units, ID 2 at -7 (two's complement, little-endian).
  const auto a = dxl::le32(15), b = dxl::le32(-7);
  EXPECT_EQ(dxl::sync_write(dxl::kGoalVelocity, 4, {{1, Bytes(a.begin(), a.end())}, {2, Bytes(b.begin(), b.end())}}),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x11, 0x00, 0x83, 0x68, 0x00, 0x04, 0x00,
                   0x01, 0x0F, 0x00, 0x00, 0x00, 0x02, 0xF9, 0xFF, 0xFF, 0xFF, 0xED, 0x08}));
  EXPECT_THROW(dxl::sync_write(dxl::kGoalVelocity, 4, {{1, Bytes{1, 2}}}), std::invalid_argument);
}

TEST(Dynamixel, SyncReadRequestOfPresentVelocityAndPosition) {
  const Bytes ids{1, 2};
  EXPECT_EQ(dxl::sync_read(dxl::kPresentVelocity, 8, ids),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x09, 0x00, 0x82, 0x80, 0x00, 0x08, 0x00, 0x01, 0x02, 0xC8, 0xEA}));
}

TEST(Dynamixel, ByteStuffingOfFFFFFDAndItsInverse) {
  EXPECT_EQ(dxl::stuff(Bytes{0xFF, 0xFF, 0xFD}), (Bytes{0xFF, 0xFF, 0xFD, 0xFD}));
  EXPECT_EQ(dxl::stuff(Bytes{0xFF, 0xFF, 0xFD, 0xFD}), (Bytes{0xFF, 0xFF, 0xFD, 0xFD, 0xFD}));
  EXPECT_EQ(dxl::stuff(Bytes{0xFF, 0xFF, 0xFF, 0xFD, 0x01}), (Bytes{0xFF, 0xFF, 0xFF, 0xFD, 0xFD, 0x01}));
  EXPECT_EQ(dxl::stuff(Bytes{0xFF, 0xFD, 0xFF, 0xFF}), (Bytes{0xFF, 0xFD, 0xFF, 0xFF}));  // no pattern: as is
  for (const Bytes& b : {Bytes{0xFF, 0xFF, 0xFD}, Bytes{0xFF, 0xFF, 0xFD, 0xFD}, Bytes{0xFF, 0xFF, 0xFF, 0xFD, 0xFD},
                         Bytes{0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFD, 0x00}})
    EXPECT_EQ(dxl::unstuff(dxl::stuff(b)), b);
  // A Goal Velocity of 0x00FDFFFF is FF FF FD 00 on the wire: one FD stuffed in, LEN counts it, the CRC covers it.
  EXPECT_EQ(
      dxl::write(1, dxl::kGoalVelocity, dxl::le32(0x00FDFFFF)),
      (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x0A, 0x00, 0x03, 0x68, 0x00, 0xFF, 0xFF, 0xFD, 0xFD, 0x00, 0xE2, 0x7A}));
}

// ID 1: Present Velocity -15, Present Position 2349; ID 2: +7, 1234.
const Bytes kStatus1{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x0C, 0x00, 0x55, 0x00, 0xF1,
                     0xFF, 0xFF, 0xFF, 0x2D, 0x09, 0x00, 0x00, 0x53, 0x6E};
const Bytes kStatus2{0xFF, 0xFF, 0xFD, 0x00, 0x02, 0x0C, 0x00, 0x55, 0x00, 0x07,
                     0x00, 0x00, 0x00, 0xD2, 0x04, 0x00, 0x00, 0x22, 0xF0};

TEST(Dynamixel, StatusPacketBuiltAndParsed) {
  const Bytes data{0xF1, 0xFF, 0xFF, 0xFF, 0x2D, 0x09, 0x00, 0x00};
  EXPECT_EQ(dxl::status_packet(1, 0, data), kStatus1);
  dxl::Decoder d;
  const auto packets = d.feed(kStatus1);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_TRUE(packets[0].is_status());
  EXPECT_EQ(packets[0].id, 1);
  EXPECT_EQ(packets[0].error(), 0);
  EXPECT_EQ(dxl::int32_at(packets[0].data(), 0), -15);
  EXPECT_EQ(dxl::int32_at(packets[0].data(), 4), 2349);
}

TEST(Dynamixel, DecoderSurvivesSplitReadsGarbageAndABadCrc) {
  Bytes stream{0x00, 0xFF, 0x12, 0xFF, 0xFF, 0xFD};  // garbage, with a false start of a header
  Bytes corrupt = kStatus1;
  corrupt[10] ^= 0x01;  // a bit flipped in the data: the CRC no longer matches
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  stream.insert(stream.end(), kStatus2.begin(), kStatus2.end());
  stream.insert(stream.end(), kStatus1.begin(), kStatus1.end());
  // Fed three bytes at a time: every packet arrives in pieces.
  dxl::Decoder d;
  std::vector<dxl::Packet> got;
  for (size_t i = 0; i < stream.size(); i += 3) {
    const auto n = std::min<size_t>(3, stream.size() - i);
    for (auto& p : d.feed(std::span(stream).subspan(i, n))) got.push_back(p);
  }
  ASSERT_EQ(got.size(), 2u);  // the corrupted one is rejected, the two good ones kept
  EXPECT_EQ(got[0].id, 2);
  EXPECT_EQ(dxl::int32_at(got[0].data(), 0), 7);
  EXPECT_EQ(dxl::int32_at(got[0].data(), 4), 1234);
  EXPECT_EQ(got[1].id, 1);
  EXPECT_EQ(d.crc_errors(), 1);
  EXPECT_EQ(d.take_crc_failures(), (std::vector<std::uint8_t>{1}));
  EXPECT_EQ(d.pending(), 0u);
  // A packet with stuffing decodes to its unstuffed parameters.
  const auto w = d.feed(dxl::write(3, dxl::kGoalVelocity, dxl::le32(0x00FDFFFF)));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].instruction, dxl::kWrite);
  EXPECT_EQ(w[0].params, (Bytes{0x68, 0x00, 0xFF, 0xFF, 0xFD, 0x00}));
  // An absurd LEN after a header is garbage, not a packet to wait for.
  EXPECT_TRUE(d.feed(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0xFF, 0xFF}).empty());
  EXPECT_EQ(d.feed(kStatus2).size(), 1u);
}

Bytes feed(dxl::Bus& bus, const Bytes& in) { return bus.feed(in); }

std::vector<dxl::Packet> replies(dxl::Bus& bus, const Bytes& in) {
  dxl::Decoder d;
  return d.feed(feed(bus, in));
}

TEST(DynamixelBus, SetupWritesAreCheckedAsTheServoDoes) {
  dxl::Bus bus({1, 2});
  const std::uint8_t velocity = dxl::kVelocityMode, on = 1, off = 0;
  auto answer = [&](const Bytes& request) {
    const auto r = replies(bus, request);
    EXPECT_EQ(r.size(), 1u);
    return r.empty() ? 0xFF : r[0].error();
  };
  EXPECT_EQ(answer(dxl::write(1, dxl::kTorqueEnable, std::span(&on, 1))), 0);
  // EEPROM (Operating Mode) with the torque on: refused.
  EXPECT_EQ(answer(dxl::write(1, dxl::kOperatingMode, std::span(&velocity, 1))), dxl::kAccessError);
  EXPECT_EQ(answer(dxl::write(1, dxl::kTorqueEnable, std::span(&off, 1))), 0);
  EXPECT_EQ(answer(dxl::write(1, dxl::kOperatingMode, std::span(&velocity, 1))), 0);
  const std::uint8_t bad_mode = 2;
  EXPECT_EQ(answer(dxl::write(1, dxl::kOperatingMode, std::span(&bad_mode, 1))), dxl::kDataRangeError);
  EXPECT_EQ(bus.operating_mode(1), dxl::kVelocityMode);
  // Goal Velocity beyond the Velocity Limit (350): Data Limit Error, and not applied.
  EXPECT_EQ(answer(dxl::write(1, dxl::kGoalVelocity, dxl::le32(-351))), dxl::kDataLimitError);
  EXPECT_EQ(answer(dxl::write(1, dxl::kGoalVelocity, dxl::le32(-350))), 0);
  EXPECT_EQ(bus.goal_velocity(1), -350);
  EXPECT_EQ(answer(dxl::write(1, dxl::kPresentPosition, dxl::le32(0))), dxl::kAccessError);  // read-only
  // Ping answers the model number; an instruction it does not emulate is an instruction error.
  const auto ping = replies(bus, dxl::ping(2));
  ASSERT_EQ(ping.size(), 1u);
  EXPECT_EQ(ping[0].data()[0] | (ping[0].data()[1] << 8), 1020);
  EXPECT_EQ(answer(dxl::packet(2, dxl::kReboot, {})), dxl::kInstructionError);
  // Nobody answers for an ID not on the bus.
  EXPECT_TRUE(feed(bus, dxl::ping(9)).empty());
  // A unicast packet with a bad CRC is answered with a CRC error.
  Bytes broken = dxl::ping(2);
  broken.back() ^= 0xFF;
  EXPECT_EQ(answer(broken), dxl::kCrcError);
}

TEST(DynamixelBus, SyncWriteSyncReadAndIntegration) {
  dxl::Bus bus({1, 2, 3});
  const std::uint8_t velocity = dxl::kVelocityMode, on = 1;
  for (std::uint8_t id : {1, 2}) {
    feed(bus, dxl::write(id, dxl::kOperatingMode, std::span(&velocity, 1)));
    feed(bus, dxl::write(id, dxl::kTorqueEnable, std::span(&on, 1)));
  }
  const auto a = dxl::le32(100), b = dxl::le32(-40);
  EXPECT_TRUE(feed(bus, dxl::sync_write(dxl::kGoalVelocity, 4,
                                        {{1, Bytes(a.begin(), a.end())}, {2, Bytes(b.begin(), b.end())}}))
                  .empty());  // Sync Write gets no answer
  EXPECT_EQ(bus.sync_writes(), 1);
  EXPECT_EQ(bus.goal_velocity(1), 100);
  EXPECT_EQ(bus.goal_velocity(2), -40);
  bus.advance(0.5);  // 100 units = 1563.3 ticks/s: 781.6 ticks in 0.5 s
  EXPECT_EQ(bus.present_position(1), 2048 + 781);
  EXPECT_EQ(bus.present_velocity(1), 100);
  EXPECT_EQ(bus.present_position(3), 2048);  // torque off: it stays
  // Hardware in the loop: the encoder readings it is given, from now on.
  bus.set_present(2, -5000, -38);
  bus.advance(1.0);
  const Bytes ids{2, 9, 1};  // 9 is not on the bus: it stays silent, the others answer in the order asked
  const auto r = replies(bus, dxl::sync_read(dxl::kPresentVelocity, 8, ids));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].id, 2);
  EXPECT_EQ(dxl::int32_at(r[0].data(), 0), -38);
  EXPECT_EQ(dxl::int32_at(r[0].data(), 4), -5000);
  EXPECT_EQ(r[1].id, 1);
  EXPECT_EQ(dxl::int32_at(r[1].data(), 4), 2048 + 2344);  // 1.5 s at 1563.3 ticks/s: 2344.96
  // A hardware error raises the alert bit of every answer.
  bus.set_hardware_error(1, 0x04);
  EXPECT_EQ(replies(bus, dxl::ping(1))[0].error(), dxl::kAlert);
}

// An in-memory line to an emulated bus: what is written is answered at once; reads come at most chunk bytes at a
// time (split reads); corrupt can spoil the next answer.
class BusLine : public ByteTransport {
 public:
  explicit BusLine(dxl::Bus& bus, size_t chunk = 1000) : bus_(bus), chunk_(chunk) {}
  void write(std::span<const std::uint8_t> bytes) override {
    written.emplace_back(bytes.begin(), bytes.end());
    Bytes r = bus_.feed(bytes);
    if (corrupt && !r.empty()) {
      corrupt(r);
      corrupt = nullptr;
    }
    if (corrupt_every && !r.empty()) corrupt_every(r);
    pending_.insert(pending_.end(), r.begin(), r.end());
  }
  std::vector<std::uint8_t> read(size_t n, std::chrono::milliseconds) override {
    std::vector<std::uint8_t> out;
    while (out.size() < std::min(n, chunk_) && !pending_.empty()) {
      out.push_back(pending_.front());
      pending_.pop_front();
    }
    return out;
  }
  std::string describe() const override { return "/dev/ttyTEST"; }
  std::vector<Bytes> written;
  std::function<void(Bytes&)> corrupt;        // the next answer
  std::function<void(Bytes&)> corrupt_every;  // every answer

 private:
  dxl::Bus& bus_;
  size_t chunk_;
  std::deque<std::uint8_t> pending_;
};

std::vector<JointCapabilities> dc_caps() {
  return capabilities_of(read_urdf_limits(std::string(GAZELAB_TEST_DATA) + "/dc_head/dc_head.urdf"));
}

// The dc head's two joints on IDs 1 and 2; the second turns the other way and sits 100 ticks off centre.
std::vector<JointCalibration> dc_calibration() {
  return {{.joint = "yaw", .channel = 1, .neutral = 2048, .direction = 1, .per_degree = 4096.0 / 360},
          {.joint = "pitch", .channel = 2, .neutral = 1948, .direction = -1, .per_degree = 4096.0 / 360}};
}

TEST(DynamixelBackend, SetupThenOneSyncWritePerRoundWithRoundedUnits) {
  dxl::Bus bus({1, 2});
  auto line = std::make_unique<BusLine>(bus, 5);  // five bytes a read: every answer split
  BusLine& l = *line;
  DynamixelBackend backend(std::move(line), dc_calibration(), dc_caps());
  // Per ID: Torque off, Operating Mode 1, Bus Watchdog 0 (a standing error cleared), Goal Velocity 0, Torque on,
  // Bus Watchdog 5 (100 ms), then Read Velocity Limit.
  ASSERT_EQ(l.written.size(), 14u);
  const std::uint8_t off = 0, mode = 1, on = 1, watchdog = 5;
  EXPECT_EQ(l.written[0], dxl::write(1, 64, std::span(&off, 1)));
  EXPECT_EQ(l.written[1], dxl::write(1, 11, std::span(&mode, 1)));
  EXPECT_EQ(l.written[2], dxl::write(1, 98, std::span(&off, 1)));
  EXPECT_EQ(l.written[3], dxl::write(1, 104, dxl::le32(0)));
  EXPECT_EQ(l.written[4], dxl::write(1, 64, std::span(&on, 1)));
  EXPECT_EQ(l.written[5], dxl::write(1, 98, std::span(&watchdog, 1)));
  EXPECT_EQ(l.written[6], dxl::read(1, 44, 4));
  EXPECT_EQ(l.written[13], dxl::read(2, 44, 4));
  EXPECT_TRUE(bus.torque(1) && bus.torque(2));
  EXPECT_EQ(bus.operating_mode(2), dxl::kVelocityMode);
  EXPECT_EQ(backend.velocity_limit("pitch"), 350);
  for (const auto& c : backend.capabilities()) {
    EXPECT_TRUE(c.velocity_mode);
    EXPECT_FALSE(c.position_mode);
  }
  // 20 deg/s = 14.56 units of 0.229 rpm -> 15 (rounded, not cut to 14); 9.5 deg/s the other way = 6.91 -> -7.
  backend.write({{"yaw", CommandMode::velocity, deg2rad(20.0)}, {"pitch", CommandMode::velocity, deg2rad(9.5)}});
  ASSERT_EQ(l.written.size(), 15u);
  EXPECT_EQ(l.written.back(), (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x11, 0x00, 0x83, 0x68, 0x00, 0x04, 0x00,
                                     0x01, 0x0F, 0x00, 0x00, 0x00, 0x02, 0xF9, 0xFF, 0xFF, 0xFF, 0xED, 0x08}));
  EXPECT_EQ(backend.packets_sent(), 1);
  // One joint named: still one packet with both, the other at its last rate.
  backend.write({{"yaw", CommandMode::velocity, deg2rad(-1000.0)}});  // beyond the URDF's 90 deg/s: clamped
  EXPECT_EQ(bus.goal_velocity(1), -65);  // 90 / 1.374 = 65.5: the last unit inside the limit (66 is 90.7 deg/s)
  EXPECT_EQ(bus.goal_velocity(2), -7);
  EXPECT_THROW(backend.write({{"yaw", CommandMode::position, 0.1}}), std::invalid_argument);
  // stop(): Goal Velocity 0 for every servo (velocity mode holds no position).
  backend.stop();
  EXPECT_EQ(bus.goal_velocity(1), 0);
  EXPECT_EQ(bus.goal_velocity(2), 0);
}

TEST(DynamixelBackend, ReadIsOneSyncReadConvertedThroughTheCalibration) {
  dxl::Bus bus({1, 2});
  auto line = std::make_unique<BusLine>(bus, 7);
  BusLine& l = *line;
  DynamixelBackend backend(std::move(line), dc_calibration(), dc_caps());
  bus.set_present(1, 2048 + 301, -15);  // 301 ticks = 26.455 deg; -15 units = -20.61 deg/s
  bus.set_present(2, 1948 - 50, 7);     // direction -1: +4.395 deg; 7 units = -9.618 deg/s
  const size_t before = l.written.size();
  const auto s = backend.read();
  ASSERT_EQ(l.written.size(), before + 1);
  EXPECT_EQ(l.written.back(), dxl::sync_read(128, 8, Bytes{1, 2}));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(rad2deg(s[0].position), 301 * 360.0 / 4096, 1e-9);
  EXPECT_NEAR(rad2deg(s[0].velocity), -15 * 0.229 * 6, 1e-9);
  EXPECT_NEAR(rad2deg(s[1].position), 50 * 360.0 / 4096, 1e-9);
  EXPECT_NEAR(rad2deg(s[1].velocity), -7 * 0.229 * 6, 1e-9);
  // One corrupted answer is refused and asked for again: the read comes through.
  l.corrupt = [](Bytes& r) { r[12] ^= 0x10; };
  EXPECT_NEAR(rad2deg(backend.read()[0].position), 301 * 360.0 / 4096, 1e-9);
  EXPECT_EQ(backend.crc_errors(), 1);
  EXPECT_EQ(backend.line_errors().at("retries"), 1);
  // Every answer corrupted: refused after the third try, naming the port.
  l.corrupt_every = [](Bytes& r) { r[12] ^= 0x10; };
  try {
    backend.read();
    FAIL() << "expected a TransportError";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/ttyTEST"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CRC"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(3 tries)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(backend.crc_errors(), 4);
}

TEST(DynamixelBackend, ServoErrorsAndMissingServosAreTransportErrors) {
  dxl::Bus partial({1});  // ID 2 is not on the bus
  try {
    DynamixelBackend backend(std::make_unique<BusLine>(partial), dc_calibration(), dc_caps(), 1000000,
                             std::chrono::milliseconds(5));
    FAIL() << "expected a TransportError";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/ttyTEST"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no answer from ID 2"), std::string::npos) << e.what();
  }
  dxl::Bus bus({1, 2});
  DynamixelBackend backend(std::make_unique<BusLine>(bus), dc_calibration(), dc_caps());
  bus.set_hardware_error(2, 0x20);  // overload
  try {
    backend.read();
    FAIL() << "expected a TransportError";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("ID 2 raised its hardware alert"), std::string::npos) << e.what();
  }
  // Calibrations a velocity-mode servo cannot take.
  auto table = dc_calibration();
  table[0].table = {{-10, 1900}, {10, 2200}};
  EXPECT_THROW(DynamixelBackend(std::make_unique<BusLine>(bus), table, dc_caps()), std::invalid_argument);
  auto shared = dc_calibration();
  shared[1].channel = 1;
  EXPECT_THROW(DynamixelBackend(std::make_unique<BusLine>(bus), shared, dc_caps()), std::invalid_argument);
}

TEST(DynamixelBackend, ReplyTimeoutFollowsTheBaudRate) {
  dxl::Bus bus({1, 2});
  DynamixelBackend slow(std::make_unique<BusLine>(bus), dc_calibration(), dc_caps(), 57600);
  DynamixelBackend fast(std::make_unique<BusLine>(bus), dc_calibration(), dc_caps(), 1000000);
  EXPECT_GT(slow.reply_timeout(), fast.reply_timeout());
  EXPECT_GE(fast.reply_timeout().count(), 20);
}

}  // namespace
}  // namespace gazelab
