// Mini SSC II and Pololu Maestro bytes, exactly as ../shared/reference/hardware-protocols.md gives them, and the
// emulators decoding them as the boards do.

#include <gtest/gtest.h>

#include "gazelab/hw/servo_protocols.hpp"

namespace gazelab {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(MiniSsc, PacketIsSyncServoPositionAndNeverCarriesFFAsData) {
  const auto p = mini_ssc_packet(2, 127);
  EXPECT_EQ(Bytes(p.begin(), p.end()), (Bytes{0xFF, 0x02, 0x7F}));
  EXPECT_EQ(mini_ssc_packet(9, 255)[2], 254);  // 255 is the sync byte
  EXPECT_EQ(mini_ssc_packet(9, 1000)[2], 254);
  EXPECT_EQ(mini_ssc_packet(9, -4)[2], 0);
  EXPECT_THROW(mini_ssc_packet(255, 0), std::invalid_argument);
}

TEST(MiniSsc, DecoderResynchronisesOnEverySyncByte) {
  MiniSscDecoder d;
  for (std::uint8_t b : Bytes{0x10, 0xFF, 0x01, 0xFF, 0x02, 0x64, 0x33, 0xFF, 0x08, 0x00}) d.feed(b);
  EXPECT_FALSE(d.position(1).has_value());  // its packet was cut short by the next sync
  EXPECT_EQ(d.position(2), 100);
  EXPECT_EQ(d.position(8), 0);  // servo 8: the second board of a chain
  EXPECT_EQ(d.packets(), 2);
}

TEST(Maestro, CompactAndPololuFormsByteExact) {
  EXPECT_EQ(maestro::set_target(2, 1500 * 4), (Bytes{0x84, 0x02, 0x70, 0x2E}));  // 1500 us on channel 2
  EXPECT_EQ(maestro::set_target(2, 1500 * 4, 12), (Bytes{0xAA, 0x0C, 0x04, 0x02, 0x70, 0x2E}));
  EXPECT_EQ(maestro::set_speed(5, 140), (Bytes{0x87, 0x05, 0x0C, 0x01}));
  EXPECT_EQ(maestro::set_acceleration(5, 4), (Bytes{0x89, 0x05, 0x04, 0x00}));
  EXPECT_EQ(maestro::get_position(3), (Bytes{0x90, 0x03}));
  EXPECT_EQ(maestro::get_errors(), (Bytes{0xA1}));
  EXPECT_EQ(maestro::get_errors(12), (Bytes{0xAA, 0x0C, 0x21}));
  EXPECT_THROW(maestro::set_target(2, 0x4000), std::invalid_argument);
}

Bytes feed(MaestroEmulator& m, const Bytes& in) {
  Bytes out;
  for (std::uint8_t b : in) {
    const auto r = m.feed(b);
    out.insert(out.end(), r.begin(), r.end());
  }
  return out;
}

TEST(MaestroEmulator, AnswersGetPositionWhileSlewingAtTheSetSpeed) {
  MaestroEmulator m;
  feed(m, maestro::set_target(2, 6000));                              // first pulse: straight there
  EXPECT_EQ(feed(m, maestro::get_position(2)), (Bytes{0x70, 0x17}));  // 6000 = 0x1770, little-endian
  feed(m, maestro::set_speed(2, 40));                                 // 40 quarter-us per 10 ms
  feed(m, maestro::set_target(2, 7000));
  m.advance(0.1);  // 400 quarter-us further
  Bytes r = feed(m, maestro::get_position(2));
  EXPECT_EQ(r[0] | (r[1] << 8), 6400);
  m.advance(1.0);
  r = feed(m, maestro::get_position(2));
  EXPECT_EQ(r[0] | (r[1] << 8), 7000);
  EXPECT_EQ(feed(m, maestro::get_errors()), (Bytes{0x00, 0x00}));
}

TEST(MaestroEmulator, MalformedInputSetsTheProtocolErrorBitAndReadingClearsIt) {
  MaestroEmulator m;
  feed(m, Bytes{0x84, 0x02});             // Set Target cut short ...
  feed(m, maestro::set_target(3, 6000));  // ... by the next command
  EXPECT_EQ(m.target(3), 6000);
  EXPECT_EQ(feed(m, maestro::get_errors()), (Bytes{0x10, 0x00}));
  EXPECT_EQ(feed(m, maestro::get_errors()), (Bytes{0x00, 0x00}));
  feed(m, Bytes{0x42});  // a data byte with no command
  EXPECT_EQ(feed(m, maestro::get_errors()), (Bytes{0x10, 0x00}));
}

TEST(MaestroEmulator, PololuFormAnswersOnlyItsOwnDeviceNumber) {
  MaestroEmulator m(24, 12);
  feed(m, maestro::set_target(1, 5000, 7));  // another device on the line
  EXPECT_EQ(m.target(1), 0);
  feed(m, maestro::set_target(1, 5000, 12));
  EXPECT_EQ(m.target(1), 5000);
  EXPECT_EQ(feed(m, maestro::get_position(1, 12)), (Bytes{0x88, 0x13}));
}

}  // namespace
}  // namespace gazelab
