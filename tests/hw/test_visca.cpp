// Sony VISCA bytes against ../shared/reference/hardware-protocols.md: packets byte for byte (the reference's -10 deg
// = FF7Bh, the ends of the D70's ranges, zoom 0x4000), the reply decoder on every reply kind, on split reads and on
// garbage; the emulated chain of EVI-D70 cameras; and a conformance suite of the backend against the chain over a
// real pseudo-terminal at 9600 baud (line time modelled). Each behaviour has a twin with the part it relies on
// switched off, which fails: an error reply is no Completion, a flood that bypasses the backend does fill the
// buffer, an unsigned reading of a negative position is wrong, a camera that is not on the line does not answer.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <thread>

#include "gazelab/core/error.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/hw/serial_backends.hpp"
#include "gazelab/hw/urdf_limits.hpp"
#include "gazelab/hw/visca.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/tools/hardware_tools.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

using namespace std::chrono_literals;
using visca::Bytes;
using visca::Reply;

TEST(Visca, PositionsAreFourNibblesOfTheirTwosComplement) {
  // The reference's example: -10 deg = -133 counts = FF7Bh.
  EXPECT_EQ(std::lround(-10.0 * visca::kCountsPerDegree), -133);
  EXPECT_EQ(visca::nibbles(static_cast<std::uint16_t>(std::int16_t{-133})),
            (std::array<std::uint8_t, 4>{0x0F, 0x0F, 0x07, 0x0B}));
  EXPECT_EQ(visca::nibbles(0x04B0), (std::array<std::uint8_t, 4>{0x00, 0x04, 0x0B, 0x00}));
  const Bytes minus10{0x0F, 0x0F, 0x07, 0x0B};
  EXPECT_EQ(visca::int16_of(minus10), -133);
  // The twin: the same nibbles read unsigned (what a decoder that never sign-extends reports) are 65403.
  EXPECT_EQ(visca::uint16_of(minus10), 0xFF7B);
  EXPECT_NE(static_cast<int>(visca::uint16_of(minus10)), -133);
  // Decoded as int16 whatever the first nibble: 8000h is the most negative, 7FFFh the most positive.
  EXPECT_EQ(visca::int16_of(Bytes{0x08, 0x00, 0x00, 0x00}), -32768);
  EXPECT_EQ(visca::int16_of(Bytes{0x07, 0x0F, 0x0F, 0x0F}), 32767);
  EXPECT_EQ(visca::int16_of(Bytes{0x00, 0x00, 0x00, 0x01}), 1);
  EXPECT_THROW(visca::int16_of(Bytes{0x10, 0x00, 0x00, 0x00}), std::invalid_argument);  // not a nibble
  EXPECT_THROW(visca::int16_of(Bytes{0x00, 0x00, 0x00}), std::invalid_argument);
}

TEST(Visca, PacketsByteExact) {
  EXPECT_EQ(visca::address_set(), (Bytes{0x88, 0x30, 0x01, 0xFF}));
  EXPECT_EQ(visca::if_clear(1), (Bytes{0x81, 0x01, 0x00, 0x01, 0xFF}));
  // Camera 1, pan -10 deg at code 18h, tilt +30 deg (400 = 0190h) at 14h.
  EXPECT_EQ(visca::pan_tilt_absolute(1, 0x18, 0x14, -133, 400),
            (Bytes{0x81, 0x01, 0x06, 0x02, 0x18, 0x14, 0x0F, 0x0F, 0x07, 0x0B, 0x00, 0x01, 0x09, 0x00, 0xFF}));
  // The ends of the D70's ranges: pan F725h..08DBh (+-170 deg), tilt FE70h..04B0h (-30..+90 deg).
  EXPECT_EQ(visca::pan_tilt_absolute(2, 0x01, 0x01, visca::kPanMin, visca::kTiltMin),
            (Bytes{0x82, 0x01, 0x06, 0x02, 0x01, 0x01, 0x0F, 0x07, 0x02, 0x05, 0x0F, 0x0E, 0x07, 0x00, 0xFF}));
  EXPECT_EQ(visca::pan_tilt_absolute(2, 0x01, 0x17, visca::kPanMax, visca::kTiltMax),
            (Bytes{0x82, 0x01, 0x06, 0x02, 0x01, 0x17, 0x00, 0x08, 0x0D, 0x0B, 0x00, 0x04, 0x0B, 0x00, 0xFF}));
  EXPECT_EQ(std::lround(170.0 * visca::kCountsPerDegree), visca::kPanMax);
  EXPECT_EQ(std::lround(-30.0 * visca::kCountsPerDegree), visca::kTiltMin);
  EXPECT_EQ(std::lround(90.0 * visca::kCountsPerDegree), visca::kTiltMax);
  EXPECT_EQ(visca::pan_tilt_stop(3, 0x05, 0x06), (Bytes{0x83, 0x01, 0x06, 0x01, 0x05, 0x06, 0x03, 0x03, 0xFF}));
  EXPECT_EQ(visca::pan_tilt_home(1), (Bytes{0x81, 0x01, 0x06, 0x04, 0xFF}));
  EXPECT_EQ(visca::zoom_direct(1, visca::kZoomTele), (Bytes{0x81, 0x01, 0x04, 0x47, 0x04, 0x00, 0x00, 0x00, 0xFF}));
  EXPECT_EQ(visca::zoom_direct(7, 0), (Bytes{0x87, 0x01, 0x04, 0x47, 0x00, 0x00, 0x00, 0x00, 0xFF}));
  EXPECT_EQ(visca::pan_tilt_inquiry(1), (Bytes{0x81, 0x09, 0x06, 0x12, 0xFF}));
  EXPECT_EQ(visca::zoom_inquiry(2), (Bytes{0x82, 0x09, 0x04, 0x47, 0xFF}));
  EXPECT_EQ(visca::cancel(1, 2), (Bytes{0x81, 0x22, 0xFF}));
  // FF is the terminator and nothing else: no data byte of any packet is FF.
  const Bytes p = visca::pan_tilt_absolute(1, 0x18, 0x17, -1, -1);
  EXPECT_EQ(std::count(p.begin(), p.end(), 0xFF), 1);
  // Out of the protocol's ranges: refused before anything is built.
  EXPECT_THROW(visca::if_clear(0), std::invalid_argument);
  EXPECT_THROW(visca::if_clear(8), std::invalid_argument);
  EXPECT_THROW(visca::pan_tilt_absolute(1, 0x19, 0x01, 0, 0), std::invalid_argument);
  EXPECT_THROW(visca::pan_tilt_absolute(1, 0x01, 0x18, 0, 0), std::invalid_argument);
  EXPECT_THROW(visca::pan_tilt_absolute(1, 0x00, 0x01, 0, 0), std::invalid_argument);
  EXPECT_THROW(visca::cancel(1, 3), std::invalid_argument);
}

TEST(Visca, SpeedCodesFromTheAssumedTable) {
  EXPECT_DOUBLE_EQ(visca::pan_speed(0x18), 100.0);  // the D70's top pan and tilt speeds
  EXPECT_DOUBLE_EQ(visca::tilt_speed(0x17), 90.0);
  EXPECT_NEAR(visca::pan_speed(0x01), 0.667, 1e-3);
  for (int code = 2; code <= visca::kPanSpeeds; ++code) EXPECT_GT(visca::pan_speed(code), visca::pan_speed(code - 1));
  // Not linear: each code about a quarter faster than the one before.
  EXPECT_GT(visca::pan_speed(0x18) - visca::pan_speed(0x17), 10 * (visca::pan_speed(0x02) - visca::pan_speed(0x01)));
  // Nearest in deg/s: 30 deg/s lies between 27.0 (12h) and 33.3 (13h); 50 between 41.7 (14h) and 51.7 (15h).
  EXPECT_EQ(visca::pan_speed_code(30.0), 0x12);
  EXPECT_EQ(visca::pan_speed_code(50.0), 0x15);
  EXPECT_EQ(visca::pan_speed_code(70.0), 0x16);
  EXPECT_EQ(visca::pan_speed_code(1000.0), 0x18);  // at most the top code
  EXPECT_EQ(visca::pan_speed_code(0.0), 0x01);     // at least the slowest
  EXPECT_EQ(visca::tilt_speed_code(90.0), 0x17);
  EXPECT_EQ(visca::tilt_speed_code(1000.0), 0x17);
  EXPECT_THROW(visca::pan_speed(0x19), std::invalid_argument);
  EXPECT_THROW(visca::tilt_speed(0x18), std::invalid_argument);
}

std::vector<Reply> decode(const Bytes& bytes) {
  visca::Decoder d;
  return d.feed(bytes);
}

TEST(ViscaDecoder, AckCompletionAnswerAndEachError) {
  auto one = [](const Bytes& b) {
    const auto r = decode(b);
    EXPECT_EQ(r.size(), 1u);
    return r.empty() ? Reply{} : r[0];
  };
  Reply r = one({0x90, 0x41, 0xFF});
  EXPECT_EQ(r.kind, Reply::Kind::ack);
  EXPECT_EQ(r.camera, 1);
  EXPECT_EQ(r.socket, 1);
  r = one({0xA0, 0x52, 0xFF});
  EXPECT_EQ(r.kind, Reply::Kind::completion);
  EXPECT_EQ(r.camera, 2);
  EXPECT_EQ(r.socket, 2);
  r = one({0x90, 0x50, 0xFF});  // IF_Clear's answer: a Completion of no socket
  EXPECT_EQ(r.kind, Reply::Kind::completion);
  EXPECT_EQ(r.socket, 0);
  // A pan-tilt answer: pan -10 deg (FF7Bh), tilt +90 deg (04B0h).
  r = one({0x90, 0x50, 0x0F, 0x0F, 0x07, 0x0B, 0x00, 0x04, 0x0B, 0x00, 0xFF});
  EXPECT_EQ(r.kind, Reply::Kind::answer);
  ASSERT_EQ(r.data.size(), 8u);
  EXPECT_EQ(r.int16_at(0), -133);
  EXPECT_EQ(r.int16_at(4), 1200);
  r = one({0xB0, 0x50, 0x04, 0x00, 0x00, 0x00, 0xFF});  // camera 3's zoom at optical tele
  EXPECT_EQ(r.kind, Reply::Kind::answer);
  EXPECT_EQ(r.camera, 3);
  EXPECT_EQ(r.uint16_at(0), visca::kZoomTele);
  EXPECT_THROW(r.int16_at(2), std::out_of_range);
  // Every error of the reference, with its name, and never an ACK or a Completion.
  for (const auto& [bytes, code, socket, name] :
       {std::tuple{Bytes{0x90, 0x60, 0x02, 0xFF}, visca::kSyntaxError, 0, "syntax error"},
        std::tuple{Bytes{0x90, 0x60, 0x03, 0xFF}, visca::kBufferFull, 0, "command buffer full"},
        std::tuple{Bytes{0x90, 0x61, 0x04, 0xFF}, visca::kCancelled, 1, "command cancelled"},
        std::tuple{Bytes{0x90, 0x62, 0x05, 0xFF}, visca::kNoSocket, 2, "no socket (to be cancelled)"},
        std::tuple{Bytes{0x90, 0x61, 0x41, 0xFF}, visca::kNotExecutable, 1, "command not executable"}}) {
    r = one(bytes);
    EXPECT_EQ(r.kind, Reply::Kind::error);
    EXPECT_NE(r.kind, Reply::Kind::completion);
    EXPECT_NE(r.kind, Reply::Kind::ack);
    EXPECT_EQ(r.error, code);
    EXPECT_EQ(r.socket, socket);
    EXPECT_STREQ(visca::error_name(r.error), name);
  }
  // What came back round the chain: Address Set with the next free address, and anything else of the controller's.
  r = one({0x88, 0x30, 0x03, 0xFF});
  EXPECT_EQ(r.kind, Reply::Kind::address_set);
  EXPECT_EQ(r.next_address, 3);
  r = one(visca::pan_tilt_inquiry(5));
  EXPECT_EQ(r.kind, Reply::Kind::returned);
  EXPECT_EQ(r.data, visca::pan_tilt_inquiry(5));
}

TEST(ViscaDecoder, ErrorRepliesAreNeverCompletions) {
  // "Not executable" for socket 1 is 61 41: the second byte is no Completion (5y) and no ACK (4y), whatever
  // its low nibble. The twin: the same reply with 6y read as "anything from the camera after the command" (as
  // libvisca's reader does) would pass for success; here only 5y counts.
  const auto r = decode({0x90, 0x61, 0x41, 0xFF, 0x90, 0x51, 0xFF});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].kind, Reply::Kind::error);
  EXPECT_EQ(r[1].kind, Reply::Kind::completion);
  // Malformed shapes are not taken for anything: an ACK of socket 3, a Completion with data, an error without its
  // code, an ACK with a byte to spare.
  visca::Decoder d;
  EXPECT_TRUE(
      d.feed(Bytes{0x90, 0x43, 0xFF, 0x90, 0x61, 0xFF, 0x90, 0x41, 0x00, 0xFF, 0x90, 0x51, 0x01, 0xFF}).empty());
  EXPECT_EQ(d.malformed(), 4);
}

TEST(ViscaDecoder, SurvivesSplitReadsAndGarbage) {
  Bytes stream{0x00, 0x12, 0xFF, 0x7E};                         // garbage, a stray terminator
  stream.insert(stream.end(), {0x90, 0x41, 0x90, 0x51, 0xFF});  // an ACK cut off by the next header
  stream.insert(stream.end(), {0xA0, 0x50, 0x0F, 0x0F, 0x07, 0x0B, 0x00, 0x00, 0x00, 0x00, 0xFF});
  for (int i = 0; i < 20; ++i) stream.push_back(0x01);  // a runaway body, never terminated
  stream.insert(stream.end(), {0x90, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C, 0x0D, 0x0E,
                               0x0F, 0x00, 0xFF});  // 18 bytes: too long for a packet
  stream.insert(stream.end(), {0xB0, 0x62, 0x41, 0xFF});
  for (size_t chunk : {1u, 2u, 3u, 7u, 1000u}) {
    SCOPED_TRACE(chunk);
    visca::Decoder d;
    std::vector<Reply> got;
    for (size_t i = 0; i < stream.size(); i += chunk) {
      const auto n = std::min(chunk, stream.size() - i);
      for (auto& r : d.feed(std::span(stream).subspan(i, n))) got.push_back(r);
    }
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[0].kind, Reply::Kind::completion);
    EXPECT_EQ(got[0].camera, 1);
    EXPECT_EQ(got[1].kind, Reply::Kind::answer);
    EXPECT_EQ(got[1].camera, 2);
    EXPECT_EQ(got[1].int16_at(0), -133);
    EXPECT_EQ(got[2].kind, Reply::Kind::error);
    EXPECT_EQ(got[2].camera, 3);
    EXPECT_EQ(got[2].error, visca::kNotExecutable);
    EXPECT_EQ(d.pending(), 0u);
    EXPECT_GT(d.discarded(), 0);
    EXPECT_GE(d.malformed(), 2);
  }
}

// The chain fed directly (no thread, no line time): every reply checked in order.
Bytes run(visca::Chain& chain, const Bytes& in) { return chain.feed(in); }

TEST(ViscaChain, AddressSetIfClearAndAMoveThatCompletes) {
  visca::Chain chain(2);
  EXPECT_EQ(run(chain, visca::address_set()), (Bytes{0x88, 0x30, 0x03, 0xFF}));  // two cameras: w = 3
  EXPECT_EQ(run(chain, visca::if_clear(2)), (Bytes{0xA0, 0x50, 0xFF}));
  // Pan -10 deg at 50 deg/s (15h: 51.7), tilt +5 deg at the same speed: ACK at once, no Completion yet.
  EXPECT_EQ(run(chain, visca::pan_tilt_absolute(1, 0x15, 0x15, -133, 67)), (Bytes{0x90, 0x41, 0xFF}));
  EXPECT_EQ(chain.busy_sockets(1), 1);
  EXPECT_TRUE(chain.advance(0.1).empty());  // 10 deg at 51.7 deg/s: 0.19 s
  EXPECT_NEAR(chain.position(1, Axis::pan), -visca::pan_speed(0x15) * 0.1 * visca::kCountsPerDegree, 1e-6);
  EXPECT_EQ(chain.advance(0.1), (Bytes{0x90, 0x51, 0xFF}));
  EXPECT_EQ(chain.position(1, Axis::pan), -133);
  EXPECT_EQ(chain.busy_sockets(1), 0);
  // The inquiry reads it back (no ACK): FF7Bh and 0043h.
  EXPECT_EQ(run(chain, visca::pan_tilt_inquiry(1)),
            (Bytes{0x90, 0x50, 0x0F, 0x0F, 0x07, 0x0B, 0x00, 0x00, 0x04, 0x03, 0xFF}));
  EXPECT_EQ(run(chain, visca::zoom_inquiry(2)), (Bytes{0xA0, 0x50, 0x00, 0x00, 0x00, 0x00, 0xFF}));
  // Camera 2 has not moved: the cameras are separate.
  EXPECT_EQ(chain.position(2, Axis::pan), 0);
  ASSERT_TRUE(chain.pan_tilt_target(1).has_value());
  EXPECT_EQ(chain.pan_tilt_target(1)->pan_speed, 0x15);
  EXPECT_FALSE(chain.pan_tilt_target(2).has_value());
}

TEST(ViscaChain, TheRealErrorReplies) {
  visca::Chain chain(1);
  // Syntax: a speed code of 00, a data byte over 0F, a length that fits no command, a command it does not model.
  Bytes bad_speed = visca::pan_tilt_absolute(1, 1, 1, 0, 0);
  bad_speed[4] = 0x00;
  Bytes bad_nibble = visca::zoom_direct(1, 0);
  bad_nibble[5] = 0x10;
  for (const Bytes& b : {bad_speed, bad_nibble, Bytes{0x81, 0x01, 0x06, 0x02, 0xFF}, Bytes{0x81, 0x01, 0x7E, 0xFF}})
    EXPECT_EQ(run(chain, b), (Bytes{0x90, 0x60, 0x02, 0xFF}));
  // Out of the D70's range, one count past each end: not executable, for the socket it would have taken.
  EXPECT_EQ(run(chain, visca::pan_tilt_absolute(1, 1, 1, visca::kPanMax + 1, 0)), (Bytes{0x90, 0x61, 0x41, 0xFF}));
  EXPECT_EQ(run(chain, visca::pan_tilt_absolute(1, 1, 1, 0, visca::kTiltMin - 1)), (Bytes{0x90, 0x61, 0x41, 0xFF}));
  EXPECT_EQ(run(chain, visca::zoom_direct(1, visca::kZoomMax + 1)), (Bytes{0x90, 0x61, 0x41, 0xFF}));
  EXPECT_EQ(chain.busy_sockets(1), 0);
  EXPECT_FALSE(chain.pan_tilt_target(1).has_value());  // nothing was taken
  // The range's own ends are fine.
  EXPECT_EQ(run(chain, visca::pan_tilt_absolute(1, 0x18, 0x17, visca::kPanMin, visca::kTiltMax)),
            (Bytes{0x90, 0x41, 0xFF}));
  // Two sockets busy (a pan-tilt move and a zoom), a third command: buffer full; inquiries still answer.
  EXPECT_EQ(run(chain, visca::zoom_direct(1, visca::kZoomTele)), (Bytes{0x90, 0x42, 0xFF}));
  EXPECT_EQ(run(chain, visca::pan_tilt_absolute(1, 1, 1, 0, 0)), (Bytes{0x90, 0x60, 0x03, 0xFF}));
  EXPECT_EQ(run(chain, visca::zoom_direct(1, 0)), (Bytes{0x90, 0x60, 0x03, 0xFF}));
  EXPECT_EQ(run(chain, visca::zoom_inquiry(1)).size(), 7u);
  EXPECT_EQ(chain.errors_sent(visca::kBufferFull), 2);
  // Cancel: socket 2's zoom stops where it is; an empty socket has nothing to cancel.
  chain.advance(0.5);
  EXPECT_EQ(run(chain, visca::cancel(1, 2)), (Bytes{0x90, 0x62, 0x04, 0xFF}));
  EXPECT_EQ(run(chain, visca::cancel(1, 2)), (Bytes{0x90, 0x62, 0x05, 0xFF}));
  EXPECT_NEAR(chain.position(1, Axis::zoom), 0x4000 / 3.0 * 0.5, 1e-6);
  EXPECT_EQ(*chain.zoom_target(1), std::lround(0x4000 / 3.0 * 0.5));
  EXPECT_TRUE(chain.advance(0.5).empty());  // no Completion for a cancelled command
  // IF_Clear empties the pan-tilt socket too, with no Completion, and stops the move.
  EXPECT_EQ(run(chain, visca::if_clear(1)), (Bytes{0x90, 0x50, 0xFF}));
  EXPECT_EQ(chain.busy_sockets(1), 0);
  EXPECT_TRUE(chain.advance(10.0).empty());
  EXPECT_GT(chain.position(1, Axis::pan), visca::kPanMin);
}

TEST(ViscaChain, ANewerMoveSupersedesTheOneStillRunning) {
  visca::Chain chain(1);
  EXPECT_EQ(run(chain, visca::pan_tilt_absolute(1, 0x10, 0x10, 1000, 0)), (Bytes{0x90, 0x41, 0xFF}));
  chain.advance(0.1);
  // Socket 2 takes the new target; socket 1 is completed at once, its target abandoned.
  EXPECT_EQ(run(chain, visca::pan_tilt_absolute(1, 0x10, 0x10, -200, 0)), (Bytes{0x90, 0x42, 0xFF, 0x90, 0x51, 0xFF}));
  EXPECT_EQ(chain.busy_sockets(1), 1);
  EXPECT_EQ(chain.superseded(), 1);
  EXPECT_EQ(chain.pan_tilt_target(1)->pan, -200);
  EXPECT_EQ(chain.advance(10.0), (Bytes{0x90, 0x52, 0xFF}));
  EXPECT_EQ(chain.position(1, Axis::pan), -200);
  // A stop: ACK and, at the next turn, its Completion; the target is where it stood.
  EXPECT_EQ(run(chain, visca::pan_tilt_stop(1, 1, 1)), (Bytes{0x90, 0x41, 0xFF}));
  EXPECT_EQ(chain.advance(0.0), (Bytes{0x90, 0x51, 0xFF}));
  EXPECT_EQ(chain.pan_tilt_target(1)->pan, -200);
}

TEST(ViscaChain, PacketsForNoCameraAndBroadcastsComeBackRoundTheRing) {
  visca::Chain chain(1);
  EXPECT_EQ(run(chain, visca::pan_tilt_inquiry(2)), visca::pan_tilt_inquiry(2));
  const Bytes clear_all{0x88, 0x01, 0x00, 0x01, 0xFF};
  EXPECT_EQ(run(chain, clear_all), clear_all);
  // Garbage before a header is dropped; a packet cut off by the next header is lost.
  EXPECT_EQ(run(chain, Bytes{0x00, 0x42, 0x81, 0x09, 0x81, 0x09, 0x04, 0x47, 0xFF}).size(), 7u);
  EXPECT_EQ(chain.packets(), 3);
}

TEST(ViscaChain, HardwareInTheLoopTakesAnAxisOver) {
  visca::Chain chain(1);
  run(chain, visca::pan_tilt_absolute(1, 0x18, 0x17, 500, 100));
  chain.set_present(1, Axis::pan, 300.0);  // the simulation moves the pan; the tilt the chain still moves itself
  chain.advance(10.0);
  EXPECT_EQ(chain.position(1, Axis::pan), 300.0);
  EXPECT_EQ(chain.position(1, Axis::tilt), 100.0);
  EXPECT_EQ(chain.busy_sockets(1), 1);  // not there yet: no Completion
  chain.set_present(1, Axis::pan, 499.2);
  EXPECT_EQ(chain.advance(0.0), (Bytes{0x90, 0x51, 0xFF}));
  EXPECT_EQ(run(chain, visca::pan_tilt_inquiry(1)),
            (Bytes{0x90, 0x50, 0x00, 0x01, 0x0F, 0x03, 0x00, 0x00, 0x06, 0x04, 0xFF}));
}

// The backend against the chain over a real pseudo-terminal, the line's time modelled at 9600 baud.

template <class Pred>
bool eventually(Pred p, std::chrono::milliseconds limit = 3000ms) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (p()) return true;
    std::this_thread::sleep_for(2ms);
  }
  return p();
}

// The PTZ stereo head's joints as head.yaml describes them (each joint's axis and camera from the spec, never from
// its name): each of its cameras at its own address, in the head's order (1, 2), pan counting against the head's
// convention as a D70's does.
const HeadSpec& ptz() { return test::head("ptz_stereo"); }
std::vector<JointCapabilities> ptz_caps() { return capabilities_of(read_urdf_limits(ptz().urdf)); }
int address_of(const JointSpec& j) {
  for (size_t c = 0; c < ptz().cameras.size(); ++c)
    if (ptz().cameras[c].name == j.camera) return static_cast<int>(c) + 1;
  return 0;
}
std::vector<JointCalibration> ptz_calibration(int cameras = 2) {
  std::vector<JointCalibration> out;
  for (const auto& j : ptz().joints) {
    if (address_of(j) > cameras) continue;
    JointCalibration c{.joint = j.name,
                       .channel = address_of(j),
                       .neutral = 0,
                       .direction = 1,
                       .per_degree = visca::kCountsPerDegree,
                       .axis = j.axis};
    if (j.axis == Axis::pan) c.direction = -1;
    out.push_back(c);
  }
  return out;
}
const JointCalibration& cal_of(const std::vector<JointCalibration>& cal, int camera, Axis axis) {
  for (const auto& c : cal)
    if (c.channel == camera && c.axis == axis) return c;
  throw std::invalid_argument("no such joint in the calibration");
}
double position_of(const std::vector<JointState>& states, const JointName& joint) {
  for (const auto& s : states)
    if (s.joint == joint) return s.position;
  return std::nan("");
}

// The reply timeout of the conformance tests: the emulator thread shares CPUs with whatever else runs, and on a
// saturated machine it can be descheduled for longer than a camera ever takes (the default timeout is tested on a
// silent line below).
constexpr auto kPatient = 3000ms;

struct Line {
  explicit Line(int cameras = 2, int baud = 9600) {
    auto pty = PtyPair::open();
    host_name = pty.host_name;
    host = std::move(pty.host);
    board = std::make_unique<EmulatorThread>(std::move(pty.device), visca::Chain(cameras), baud);
  }
  template <class F>
  auto chain(F&& f) {
    return board->with_visca(std::forward<F>(f));
  }
  std::unique_ptr<PtyTransport> host;
  std::string host_name;
  std::unique_ptr<EmulatorThread> board;
};

TEST(ViscaConformance, StartUpSetsAddressesClearsAndAsksWhereEachCameraIs) {
  Line line(2);
  const auto cal = ptz_calibration();
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  EXPECT_EQ(backend.cameras_on_line(), 2);
  // Address Set, IF_Clear to each, a pan-tilt and a zoom inquiry to each: every packet an answer, and counted.
  EXPECT_EQ(backend.packets_sent(), 7);
  EXPECT_EQ(line.board->packets(), 7);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.bytes_received(); }), backend.bytes_sent());
  EXPECT_EQ(backend.busy_sockets(1), 0);
  for (const auto& c : backend.capabilities()) {
    EXPECT_TRUE(c.position_mode);
    EXPECT_FALSE(c.velocity_mode);
    const JointCalibration& k =
        *std::find_if(cal.begin(), cal.end(), [&](const auto& x) { return x.joint == c.joint; });
    EXPECT_EQ(c.speed_mode, k.axis != Axis::zoom);
    // The URDF's and the D70's top speeds: 100 deg/s pan, 90 deg/s tilt (the URDF keeps 6 decimals of rad).
    if (k.axis != Axis::zoom) {
      EXPECT_NEAR(rad2deg(c.max_velocity), k.axis == Axis::pan ? 100.0 : 90.0, 1e-4);
    }
    EXPECT_NEAR(c.resolution, k.axis == Axis::zoom ? 1.0 / 0x4000 : deg2rad(0.075), 1e-12);
  }
  // The twin: the rig maps camera 2 but only one camera is on the line: Address Set says so, naming the port.
  Line one(1);
  try {
    ViscaBackend lonely(std::move(one.host), cal, ptz_caps(), 9600, kPatient);
    FAIL() << "expected a TransportError";
  } catch (const TransportError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(one.host_name), std::string::npos) << what;
    EXPECT_NE(what.find("Address Set found 1 camera(s)"), std::string::npos) << what;
    EXPECT_NE(what.find("camera 2"), std::string::npos) << what;
  }
}

TEST(ViscaConformance, SilenceIsATransportErrorNamingThePort) {
  // Nobody on the line: the first exchange times out. The default timeout at 9600 baud: 50 ms, two fields (34 ms)
  // and twice the 18 bytes of an absolute move and its ACK (37.5 ms).
  for (const auto& [timeout, text] : {std::pair{30ms, "30 ms"}, std::pair{0ms, "122 ms"}}) {
    auto pty = PtyPair::open();
    try {
      ViscaBackend backend(std::move(pty.host), ptz_calibration(1), ptz_caps(), 9600, timeout);
      FAIL() << "expected a TransportError";
    } catch (const TransportError& e) {
      EXPECT_NE(std::string(e.what()).find(pty.host_name + ": Address Set: no answer within " + text),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(ViscaConformance, AMoveCompletesAndReadsBackWhereItWent) {
  Line line(1);
  const auto cal = ptz_calibration(1);
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  const auto& pan = cal_of(cal, 1, Axis::pan);
  const auto& tilt = cal_of(cal, 1, Axis::tilt);
  const auto& zoom = cal_of(cal, 1, Axis::zoom);
  // Pan 20 deg (the head's left: -267 counts through direction -1) at 50 deg/s, tilt 12.5 deg at the joint's top
  // speed, zoom halfway.
  backend.write({{pan.joint, CommandMode::position_speed, deg2rad(20.0), deg2rad(50.0)},
                 {tilt.joint, CommandMode::position, deg2rad(12.5)},
                 {zoom.joint, CommandMode::position, 0.5}});
  EXPECT_EQ(backend.commands_sent(), 2);  // one Pan-tilt Absolute, one Zoom Direct
  EXPECT_EQ(backend.busy_sockets(1), 2);  // both ACKed, neither complete
  const auto target = line.chain([](visca::Chain& c) { return c.pan_tilt_target(1); });
  ASSERT_TRUE(target.has_value());
  EXPECT_EQ(target->pan, -267);
  EXPECT_EQ(target->tilt, 167);
  EXPECT_EQ(target->pan_speed, 0x15);   // 50 deg/s: 51.7
  EXPECT_EQ(target->tilt_speed, 0x17);  // the URDF's 90 deg/s
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.zoom_target(1); }), 0x2000);
  // Protocol-neutral, as the simulation takes it: a position at a speed for pan, a position for zoom.
  const auto decoded = line.board->decoded_command(pan);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->mode, CommandMode::position_speed);
  EXPECT_NEAR(rad2deg(decoded->value), 20.025, 1e-3);  // 267 counts
  EXPECT_NEAR(rad2deg(decoded->speed), visca::pan_speed(0x15), 1e-9);
  const auto decoded_zoom = line.board->decoded_command(zoom);
  ASSERT_TRUE(decoded_zoom.has_value());
  EXPECT_EQ(decoded_zoom->mode, CommandMode::position);
  EXPECT_DOUBLE_EQ(decoded_zoom->value, 0.5);
  // The zoom takes 1.5 s, the pan 0.39 s: the chain completes both, and the backend frees their sockets.
  ASSERT_TRUE(eventually([&] { return line.chain([](visca::Chain& c) { return c.busy_sockets(1); }) == 0; }));
  const auto states = backend.read();
  EXPECT_EQ(backend.busy_sockets(1), 0);
  EXPECT_NEAR(rad2deg(position_of(states, pan.joint)), 20.025, 1e-9);
  EXPECT_NEAR(rad2deg(position_of(states, tilt.joint)), 12.525, 1e-9);
  EXPECT_DOUBLE_EQ(position_of(states, zoom.joint), 0.5);
  EXPECT_EQ(backend.error_replies(), 0);
}

// Between counts, each side of the centre, and at the limits, as the Mini SSC, Maestro and Dynamixel encodings are
// (test_backends.cpp, Encoding.*): the nearest count, and past a limit the last count inside it. Pan turns the
// other way (direction -1): +10.6 counts of angle is -10.6 on the camera, -11 (truncation: -10).
TEST(ViscaEncoding, NearestCountOnEitherSideAndInsideTheLimits) {
  const auto cal = ptz_calibration(1);
  const auto& pan = cal_of(cal, 1, Axis::pan);
  const auto& tilt = cal_of(cal, 1, Axis::tilt);
  const auto& zoom = cal_of(cal, 1, Axis::zoom);
  double pan_max = 0, tilt_min = 0;
  for (const auto& c : ptz_caps()) {
    if (c.joint == pan.joint) pan_max = rad2deg(c.max_position);
    if (c.joint == tilt.joint) tilt_min = rad2deg(c.min_position);
  }
  const double count = visca::kDegreesPerCount;
  struct Case {
    JointName joint;
    double value;  // deg (zoom: 0..1)
    int expected;  // counts
  };
  const std::vector<Case> cases{
      {pan.joint, 10.6 * count, -11},
      {pan.joint, 10.4 * count, -10},
      {pan.joint, -10.6 * count, 11},
      {pan.joint, -10.4 * count, 10},
      {tilt.joint, 7.6 * count, 8},
      {tilt.joint, -7.6 * count, -8},
      {pan.joint, 200.0, static_cast<int>(std::ceil(-pan_max / count))},   // 170 deg: -2266.67 -> -2266, not -2267
      {tilt.joint, -60.0, static_cast<int>(std::ceil(tilt_min / count))},  // -30 deg: -400.0 -> -400
      {zoom.joint, 100.6 / visca::kZoomTele, 101},
      {zoom.joint, 100.4 / visca::kZoomTele, 100},
      {zoom.joint, 2.0, visca::kZoomTele},  // past the joint's range (0..1): its top, tele
  };
  for (const auto& c : cases) {
    Line line(1);
    ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
    const bool is_zoom = c.joint == zoom.joint;
    backend.write({{c.joint, CommandMode::position, is_zoom ? c.value : deg2rad(c.value)}});
    if (is_zoom) {
      EXPECT_EQ(line.chain([](visca::Chain& ch) { return ch.zoom_target(1); }), c.expected) << c.value;
      continue;
    }
    const auto target = line.chain([](visca::Chain& ch) { return ch.pan_tilt_target(1); });
    ASSERT_TRUE(target.has_value()) << c.joint;
    EXPECT_EQ(c.joint == pan.joint ? target->pan : target->tilt, c.expected) << c.joint << " at " << c.value;
  }
}

TEST(ViscaConformance, ANegativePositionReadsBackNegative) {
  Line line(1);
  const auto cal = ptz_calibration(1);
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  const auto& pan = cal_of(cal, 1, Axis::pan);
  const auto& tilt = cal_of(cal, 1, Axis::tilt);
  // Pan 10 deg to the head's right is +133 on the camera; tilt 10 deg down is -133 (FF7Bh), its first nibble F.
  backend.write(
      {{pan.joint, CommandMode::position, deg2rad(-10.0)}, {tilt.joint, CommandMode::position, deg2rad(-10.0)}});
  ASSERT_TRUE(eventually([&] { return line.chain([](visca::Chain& c) { return c.busy_sockets(1); }) == 0; }));
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.position(1, Axis::tilt); }), -133);
  const auto states = backend.read();
  EXPECT_NEAR(rad2deg(position_of(states, pan.joint)), -9.975, 1e-9);
  EXPECT_NEAR(rad2deg(position_of(states, tilt.joint)), -9.975, 1e-9);
  // The twin: the bytes the camera answered, read unsigned, would put the tilt at +4905 deg.
  const Bytes answer = line.chain([](visca::Chain& c) { return c.feed(visca::pan_tilt_inquiry(1)); });
  ASSERT_EQ(answer.size(), 11u);
  EXPECT_EQ(answer[6], 0x0F);
  EXPECT_GT(visca::uint16_of(std::span(answer).subspan(6, 4)) * visca::kDegreesPerCount, 4000.0);
}

TEST(ViscaConformance, AFloodNeverPutsAThirdCommandInFlight) {
  Line line(1);
  const auto cal = ptz_calibration(1);
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  const auto& pan = cal_of(cal, 1, Axis::pan);
  const auto& zoom = cal_of(cal, 1, Axis::zoom);
  // 40 rounds as fast as the line takes them, each with a new pan target and a new zoom target: far more than two
  // sockets can hold while the moves run.
  const int rounds = 40;
  for (int k = 0; k < rounds; ++k)
    backend.write({{pan.joint, CommandMode::position, deg2rad(-30.0 + 1.5 * k)},
                   {zoom.joint, CommandMode::position, (k % 2 ? 0.9 : 0.1) - 0.001 * k}});
  // The camera never refused a command: none arrived while both sockets were busy. It saw exactly the bytes the
  // backend sent, and fewer commands than the rounds asked for: the newest target replaced each one not yet sent.
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.errors_sent(visca::kBufferFull); }), 0);
  EXPECT_EQ(backend.error_replies(), 0);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.bytes_received(); }), backend.bytes_sent());
  EXPECT_LT(backend.commands_sent(), 2 * rounds);
  EXPECT_LE(backend.busy_sockets(1), visca::kSockets);
  // The last targets are the ones the camera ends up with, once sockets free up.
  ASSERT_TRUE(eventually([&] {
    backend.write({});
    return !backend.waiting(1);
  }));
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.pan_tilt_target(1)->pan; }),
            std::lround(-pan.per_degree * (-30.0 + 1.5 * (rounds - 1))));
  EXPECT_EQ(line.chain([](visca::Chain& c) { return *c.zoom_target(1); }),
            std::lround((0.9 - 0.001 * (rounds - 1)) * 0x4000));
}

TEST(ViscaConformance, TheLastTargetWaitingForASocketIsSentBeforeTheBackendGoes) {
  Line line(1);
  const auto cal = ptz_calibration(1);
  const auto& pan = cal_of(cal, 1, Axis::pan);
  const auto& zoom = cal_of(cal, 1, Axis::zoom);
  {
    ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
    // A long slow pan and a short zoom hold both sockets; the rest pose then waits for one.
    backend.write({{pan.joint, CommandMode::position_speed, deg2rad(90.0), deg2rad(5.0)},
                   {zoom.joint, CommandMode::position, 0.1}});
    backend.write({{pan.joint, CommandMode::position, 0.0}});
    EXPECT_TRUE(backend.waiting(1));
    EXPECT_EQ(line.chain([](visca::Chain& c) { return c.pan_tilt_target(1)->pan; }), -1200);
  }  // the zoom completes in 0.3 s, and its socket takes the rest pose
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.pan_tilt_target(1)->pan; }), 0);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.errors_sent(visca::kBufferFull); }), 0);
}

TEST(ViscaConformance, ARawFloodThatIgnoresTheSocketsGetsBufferFull) {
  // The twin of the flood: the same kind of commands written straight onto the line, no waiting for sockets.
  Line line(1);
  Bytes flood;
  for (int k = 0; k < 3; ++k) {
    const auto pt = visca::pan_tilt_absolute(1, 0x01, 0x01, static_cast<std::int16_t>(-1000 + 10 * k), 0);
    const auto z = visca::zoom_direct(1, static_cast<std::uint16_t>(0x1000 * (k + 1)));
    flood.insert(flood.end(), pt.begin(), pt.end());
    flood.insert(flood.end(), z.begin(), z.end());
  }
  line.host->write(flood);
  visca::Decoder d;
  std::vector<Reply> replies;
  ASSERT_TRUE(eventually([&] {
    for (auto& r : d.feed(line.host->read(64, 5ms))) replies.push_back(r);
    return replies.size() >= 6;
  }));
  EXPECT_EQ(replies[0].kind, Reply::Kind::ack);
  EXPECT_EQ(replies[1].kind, Reply::Kind::ack);
  const bool full = std::any_of(replies.begin(), replies.end(), [](const Reply& r) {
    return r.kind == Reply::Kind::error && r.error == visca::kBufferFull && r.socket == 0;
  });
  EXPECT_TRUE(full);
  EXPECT_GE(line.chain([](visca::Chain& c) { return c.errors_sent(visca::kBufferFull); }), 1);
}

TEST(ViscaConformance, OutOfRangeIsReportedNeverTakenForSuccess) {
  // A calibration that maps the head's range past the camera's: 0 deg pan sits at 2000 counts, and the D70 stops
  // at 2267 (+170 deg).
  Line line(1);
  auto cal = ptz_calibration(1);
  for (auto& c : cal)
    if (c.axis == Axis::pan) c.neutral = 2000;
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  const auto& pan = cal_of(cal, 1, Axis::pan);
  // The twin first: within the camera's range (-10 deg: 2133 counts) the move is taken.
  backend.write({{pan.joint, CommandMode::position, deg2rad(-10.0)}});
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.pan_tilt_target(1)->pan; }), 2133);
  EXPECT_EQ(backend.error_replies(), 0);
  // -30 deg: 2400 counts. The camera answers "not executable"; the backend says so, naming port, camera and command.
  try {
    backend.write({{pan.joint, CommandMode::position, deg2rad(-30.0)}});
    FAIL() << "expected a TransportError";
  } catch (const TransportError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(line.host_name), std::string::npos) << what;
    EXPECT_NE(what.find("camera 1"), std::string::npos) << what;
    EXPECT_NE(what.find("Pan-tilt Absolute to pan 2400"), std::string::npos) << what;
    EXPECT_NE(what.find("command not executable (90 6"), std::string::npos) << what;
  }
  EXPECT_EQ(backend.error_replies(), 1);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.errors_sent(visca::kNotExecutable); }), 1);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.pan_tilt_target(1)->pan; }), 2133);  // not moved on
}

TEST(ViscaConformance, TwoCamerasOnOneLineAnswerSeparately) {
  Line line(2);
  const auto cal = ptz_calibration(2);
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  backend.write({{cal_of(cal, 1, Axis::pan).joint, CommandMode::position, deg2rad(15.0)},
                 {cal_of(cal, 1, Axis::tilt).joint, CommandMode::position, deg2rad(-5.0)},
                 {cal_of(cal, 2, Axis::pan).joint, CommandMode::position, deg2rad(-25.0)},
                 {cal_of(cal, 2, Axis::tilt).joint, CommandMode::position, deg2rad(30.0)},
                 {cal_of(cal, 2, Axis::zoom).joint, CommandMode::position, 0.25}});
  ASSERT_TRUE(eventually(
      [&] { return line.chain([](visca::Chain& c) { return c.busy_sockets(1) + c.busy_sockets(2); }) == 0; }));
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.position(1, Axis::pan); }), -200);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.position(2, Axis::pan); }), 333);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.position(1, Axis::zoom); }), 0);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.position(2, Axis::zoom); }), 0x1000);
  const auto states = backend.read();
  EXPECT_NEAR(rad2deg(position_of(states, cal_of(cal, 1, Axis::pan).joint)), 15.0, 0.0375);
  EXPECT_NEAR(rad2deg(position_of(states, cal_of(cal, 1, Axis::tilt).joint)), -5.0, 0.0375);
  EXPECT_NEAR(rad2deg(position_of(states, cal_of(cal, 2, Axis::pan).joint)), -25.0, 0.0375);
  EXPECT_NEAR(rad2deg(position_of(states, cal_of(cal, 2, Axis::tilt).joint)), 30.0, 0.0375);
  EXPECT_DOUBLE_EQ(position_of(states, cal_of(cal, 2, Axis::zoom).joint), 0.25);
  EXPECT_DOUBLE_EQ(position_of(states, cal_of(cal, 1, Axis::zoom).joint), 0.0);
  // On the wire: camera 1 answers from 90, camera 2 from A0.
  const auto answers = line.chain([](visca::Chain& c) {
    return std::pair{c.feed(visca::zoom_inquiry(1)), c.feed(visca::zoom_inquiry(2))};
  });
  EXPECT_EQ(answers.first, (Bytes{0x90, 0x50, 0x00, 0x00, 0x00, 0x00, 0xFF}));
  EXPECT_EQ(answers.second, (Bytes{0xA0, 0x50, 0x01, 0x00, 0x00, 0x00, 0xFF}));
}

TEST(ViscaConformance, StopCancelsTheMovesAndHoldsWhereTheyStopped) {
  Line line(1);
  const auto cal = ptz_calibration(1);
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  const auto& pan = cal_of(cal, 1, Axis::pan);
  const auto& zoom = cal_of(cal, 1, Axis::zoom);
  backend.write({{pan.joint, CommandMode::position_speed, deg2rad(-150.0), deg2rad(20.0)},
                 {zoom.joint, CommandMode::position, 1.0}});
  std::this_thread::sleep_for(200ms);
  backend.stop();                         // Cancel both sockets, then Pan-tilt Stop, then read where they are
  EXPECT_EQ(backend.error_replies(), 0);  // a Cancel's "cancelled" is its answer, not an error
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.errors_sent(visca::kCancelled); }), 2);
  const auto held = line.chain([](visca::Chain& c) {
    return std::pair{c.position(1, Axis::pan), c.position(1, Axis::zoom)};
  });
  EXPECT_GT(held.first, 20 * 0.15 * visca::kCountsPerDegree);  // under way (20 deg/s for 0.2 s and more) ...
  EXPECT_LT(held.first, 150 * visca::kCountsPerDegree);        // ... and stopped far short
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.position(1, Axis::pan); }), held.first);
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.position(1, Axis::zoom); }), held.second);
  EXPECT_TRUE(eventually([&] { return line.chain([](visca::Chain& c) { return c.busy_sockets(1); }) == 0; }));
  // The decoded command holds there (hardware in the loop holds the simulated camera).
  const auto decoded = line.board->decoded_command(pan);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_NEAR(decoded->value, pan.to_joint(std::round(held.first)), 1e-12);
  // Moving on after a stop starts from where it stopped.
  backend.write({{pan.joint, CommandMode::position, 0.0}});
  EXPECT_EQ(line.chain([](visca::Chain& c) { return c.pan_tilt_target(1)->pan; }), 0);
}

TEST(ViscaConformance, RepliesComeNoSoonerThanTheLineBringsThem) {
  // A pan-tilt inquiry (5 bytes) and its answer (11): 16 bytes of 10 bits at 9600 baud, 16.7 ms. The twin: with no
  // line time (baud 0), the answer comes as soon as the packet is in, sooner than the line could carry it.
  auto round_trip = [](int baud) {
    Line line(1, baud);
    std::vector<double> ms;
    for (int k = 0; k < 9; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      line.host->write(visca::pan_tilt_inquiry(1));
      const auto answer = line.host->read(11, 500ms);
      EXPECT_EQ(answer.size(), 11u);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    return ms;
  };
  const double wire_ms = 16 * 10.0 / 9600 * 1000;
  const auto at_9600 = round_trip(9600);
  EXPECT_GE(at_9600.front(), wire_ms - 0.1);  // never sooner, not once
  EXPECT_LT(at_9600[4], wire_ms + 5.0);       // the median (a busy machine delays some, never hastens any)
  const auto instant = round_trip(0);
  EXPECT_LT(instant[4], wire_ms / 2);
}

// The serial budget: a full cycle per camera is one Pan-tilt Absolute and its ACK, a pan-tilt inquiry and a zoom
// inquiry (18 + 16 + 12 bytes: 47.9 ms at 9600 baud), measured on the emulated line for both cameras.
TEST(ViscaConformance, SerialBudgetPerCameraPerCycle) {
  Line line(2);
  const auto cal = ptz_calibration(2);
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  const int cycles = 15;
  std::vector<double> write_ms, read_ms;
  for (int k = 0; k < cycles; ++k) {
    // Small steps (0.3 deg) that finish within the cycle: each write finds a free socket, as in steady tracking.
    std::vector<JointCommand> commands;
    for (int cam = 1; cam <= 2; ++cam)
      commands.push_back({cal_of(cal, cam, Axis::pan).joint, CommandMode::position, deg2rad(0.3 * (k + 1))});
    auto t0 = std::chrono::steady_clock::now();
    backend.write(commands);
    auto t1 = std::chrono::steady_clock::now();
    backend.read();
    auto t2 = std::chrono::steady_clock::now();
    write_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count() / 2);
    read_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count() / 2);
  }
  EXPECT_EQ(backend.commands_sent(), 2 * cycles);
  // Medians: a busy machine can only add to a cycle, now and then.
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double per_camera_write = median(write_ms), per_camera_read = median(read_ms);
  const double per_camera = per_camera_write + per_camera_read;
  std::printf(
      "VISCA at 9600 baud, per camera per cycle: absolute move + ACK %.1f ms, pan-tilt + zoom inquiries "
      "%.1f ms, total %.1f ms (wire alone: 18.75 + 29.17 = 47.9 ms); two cameras %.1f ms a cycle\n",
      per_camera_write, per_camera_read, per_camera, 2 * per_camera);
  RecordProperty("per_camera_ms", std::to_string(per_camera));
  EXPECT_GE(per_camera_write, 18.75 - 0.1);
  EXPECT_GE(per_camera_read, 29.17 - 0.1);
  EXPECT_LT(per_camera, 47.9 * 1.5);
  EXPECT_GT(2 * per_camera, 40.0);  // two cameras do not fit a 40 ms frame
}

TEST(ViscaBackend, RefusesWhatACameraCannotDo) {
  Line line(2);
  const auto cal = ptz_calibration(2);
  ViscaBackend backend(std::move(line.host), cal, ptz_caps(), 9600, kPatient);
  EXPECT_THROW(backend.write({{cal_of(cal, 1, Axis::pan).joint, CommandMode::velocity, 0.1}}), std::invalid_argument);
  // Refused before anything goes on the line (the transport is never used).
  auto refused = [&](std::vector<JointCalibration> c) {
    EXPECT_THROW(ViscaBackend(std::make_unique<PtyTransport>(-1, "unused"), c, ptz_caps()), std::invalid_argument);
  };
  auto changed = [&](auto f) {
    auto c = cal;
    f(c);
    return c;
  };
  refused(changed([](auto& c) { c[0].axis = Axis::roll; }));
  refused(changed([](auto& c) { c[0].channel = 8; }));
  refused(changed([](auto& c) { c[0].table = {{-10, -133}, {10, 133}}; }));
  refused(changed([](auto& c) {
    for (auto& k : c)
      if (k.channel == 2 && k.axis == Axis::tilt) k.axis = Axis::pan;  // two pans on camera 2
  }));
}

TEST(ViscaRig, ShippedRigsMapEachJointToItsCameraAndAxisAsTheHeadSays) {
  for (const char* file : {"rigs/ptz_emulated.yaml", "rigs/ptz_visca.yaml"}) {
    SCOPED_TRACE(file);
    const Rig rig = load_rig(data_dir() / file);
    EXPECT_EQ(rig.actuators.type, "visca");
    EXPECT_EQ(rig.actuators.baud, 9600);
    EXPECT_TRUE(rig.actuators.drives_simulation());
    EXPECT_EQ(rig.head, ptz().name);
    ASSERT_EQ(rig.actuators.joints.size(), ptz().joints.size());
    std::map<std::string, int> address;  // the head's camera -> its address on the line: one each, all different
    for (const auto& j : rig.actuators.joints) {
      const JointSpec* spec = ptz().joint(j.joint);
      ASSERT_NE(spec, nullptr) << j.joint;
      EXPECT_EQ(j.axis, spec->axis) << j.joint;
      const auto [it, fresh] = address.emplace(spec->camera, j.channel);
      EXPECT_EQ(it->second, j.channel) << j.joint;
    }
    EXPECT_EQ(address.size(), ptz().cameras.size());
    std::set<int> distinct;
    for (const auto& [camera, a] : address) distinct.insert(a);
    EXPECT_EQ(distinct.size(), address.size());
  }
  EXPECT_TRUE(load_rig(data_dir() / "rigs/ptz_emulated.yaml").actuators.emulated());
  EXPECT_EQ(load_rig(data_dir() / "rigs/ptz_visca.yaml").cameras.sources.size(), ptz().cameras.size());
}

TEST(ViscaRig, AnEmulatedRigConnectsThroughTheRegistry) {
  const Rig rig = load_rig(data_dir() / "rigs/ptz_emulated.yaml");
  SerialConnection c = connect_rig(rig, ptz().urdf);
  ASSERT_TRUE(c.board);
  EXPECT_EQ(c.board->kind(), EmulatorThread::Kind::visca);
  EXPECT_EQ(c.board->with_visca([](visca::Chain& chain) { return chain.cameras(); }), 2);
  const JointCalibration& tilt = cal_of(rig.actuators.joints, 2, Axis::tilt);
  c.backend->write({{tilt.joint, CommandMode::position, deg2rad(-12.0)}});
  ASSERT_TRUE(eventually([&] { return c.board->packets() == c.backend->packets_sent(); }));
  const auto decoded = c.board->decoded_command(tilt);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->mode, CommandMode::position_speed);
  EXPECT_NEAR(rad2deg(decoded->value), -12.0, 0.0375);
  // Hardware in the loop: what the simulation reports is what the next inquiry reads.
  c.board->report_state(tilt, deg2rad(-7.5), 0.0);
  EXPECT_NEAR(rad2deg(position_of(c.backend->read(), tilt.joint)), -7.5, 0.0375);
}

TEST(ViscaRig, BadJointsAreRefusedWithFileLineAndKey) {
  const auto dir = test::scratch_dir("visca-rig");
  auto message = [&](const std::string& joints) {
    std::ofstream(dir / "rig.yaml") << "actuators:\n  type: visca\n  port: emulated\n  baud: 9600\n  joints:\n"
                                    << joints << "cameras: sim\n";
    try {
      load_rig(dir / "rig.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (dir / "rig.yaml").string();
  EXPECT_NE(message("    a: {camera: 1}\n").find(file + ":6: actuators.joints.a.axis: missing"), std::string::npos)
      << message("    a: {camera: 1}\n");
  EXPECT_NE(
      message("    a: {camera: 1, axis: roll}\n").find(file + ":6: actuators.joints.a.axis: expected pan, tilt, zoom"),
      std::string::npos);
  EXPECT_NE(message("    a: {camera: 0, axis: pan}\n").find(file + ":6: actuators.joints.a.camera: must be at least 1"),
            std::string::npos)
      << message("    a: {camera: 0, axis: pan}\n");
  const std::string twice = "    a: {camera: 1, axis: pan}\n    b: {camera: 1, axis: pan}\n";
  EXPECT_NE(message(twice).find(file + ":7: actuators.joints.b.camera: camera 1 already has its pan on a"),
            std::string::npos)
      << message(twice);
  EXPECT_EQ(message("    a: {camera: 1, axis: pan}\n    b: {camera: 1, axis: tilt}\n    c: {camera: 1, axis: zoom}\n"),
            "no error");
  EXPECT_NE(message("    z: {camera: 1, axis: zoom, per_degree: 2}\n")
                .find(file + ":6: actuators.joints.z.per_degree: a zoom joint takes no calibration"),
            std::string::npos);
  EXPECT_NE(message("    a: {camera: 1, axis: pan, table: [[0, 0], [10, 133]]}\n").find("linear calibration only"),
            std::string::npos);
  std::ofstream(dir / "baud.yaml") << "actuators:\n  type: visca\n  port: emulated\n  baud: 38400\n  joints:\n"
                                      "    a: {camera: 1, axis: pan}\ncameras: sim\n";
  EXPECT_THROW(load_rig(dir / "baud.yaml"), ConfigError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
