// The emulators' command parsers, fed any bytes in pieces, time passing between them (the first byte picks the
// board): the Mini SSC II keeps positions 0..254, the Maestro 14-bit targets and positions and replies of two bytes at
// most, and what the Dynamixel bus and the VISCA chain answer is always well formed (every reply decodes, none is
// discarded, malformed or fails its CRC).

#include <cmath>

#include "fuzz_support.hpp"
#include "gazelab/hw/dynamixel.hpp"
#include "gazelab/hw/servo_protocols.hpp"
#include "gazelab/hw/visca.hpp"

namespace {

using namespace gazelab;
namespace dxl = gazelab::dynamixel;

void mini_ssc(std::span<const std::uint8_t> data) {
  MiniSscDecoder d;
  for (auto c : fuzz::chunks(data))
    for (auto b : c) d.feed(b);
  for (int servo = 0; servo < 255; ++servo)
    if (const auto p = d.position(servo)) fuzz::check(*p >= 0 && *p <= 254, "Mini SSC: position out of 0..254");
  fuzz::check(d.packets() <= static_cast<long>(data.size() / 3), "Mini SSC: more packets than bytes allow");
}

void maestro_board(std::span<const std::uint8_t> data) {
  MaestroEmulator m;
  for (auto c : fuzz::chunks(data)) {
    for (auto b : c) {
      const auto reply = m.feed(b);
      // Get Moving State answers one byte, Get Position and Get Errors two, the rest nothing.
      fuzz::check(reply.size() <= 2, "Maestro: a reply of " + std::to_string(reply.size()) + " bytes");
    }
    m.advance(0.01);
  }
  for (int ch = 0; ch < 24; ++ch) {
    fuzz::check(m.target(ch) >= 0 && m.target(ch) <= 0x3FFF, "Maestro: a target beyond 14 bits");
    fuzz::check(m.position(ch) >= 0 && m.position(ch) <= 0x3FFF, "Maestro: a position beyond 14 bits");
  }
}

void bus(std::span<const std::uint8_t> data) {
  dxl::Bus b({1, 2, 3, 4, 5});
  dxl::Decoder replies;
  size_t bytes = 0;
  for (auto c : fuzz::chunks(data)) {
    const auto out = b.feed(c);
    bytes += out.size();
    for (const auto& p : replies.feed(out)) fuzz::check(p.is_status(), "Dynamixel bus: a reply that is no status");
    b.advance(0.01);
  }
  fuzz::check(replies.crc_errors() == 0 && replies.discarded() == 0 && replies.pending() == 0,
              "Dynamixel bus: a malformed reply (" + std::to_string(bytes) + " bytes)");
}

// Each packet the chain sends, split at FF: a camera's (z0 ...) decodes as one reply; one of the controller's (8x ...)
// came back round the ring as it was sent, garbage included, and is not the chain's to mend.
void check_chain_output(const visca::Bytes& out) {
  for (size_t at = 0; at < out.size();) {
    size_t end = at;
    while (end < out.size() && out[end] != 0xFF) ++end;
    fuzz::check(end < out.size(), "VISCA chain: a reply without its terminator");
    const std::span<const std::uint8_t> packet(out.data() + at, end + 1 - at);
    if (packet[0] >= 0x90) {
      visca::Decoder d;
      const auto replies = d.feed(packet);
      fuzz::check(replies.size() == 1 && d.malformed() == 0 && d.discarded() == 0,
                  "VISCA chain: a camera's reply that does not decode");
    } else {
      fuzz::check(packet[0] >= 0x80, "VISCA chain: a packet that starts with no header");
    }
    at = end + 1;
  }
}

void chain(std::span<const std::uint8_t> data) {
  visca::Chain c(2);
  for (auto piece : fuzz::chunks(data)) {
    check_chain_output(c.feed(piece));
    check_chain_output(c.advance(0.05));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> rest(data + 1, size - 1);
  switch (data[0] % 4) {
    case 0:
      mini_ssc(rest);
      break;
    case 1:
      maestro_board(rest);
      break;
    case 2:
      bus(rest);
      break;
    default:
      chain(rest);
      break;
  }
  return 0;
}
