// Dynamixel 2.0 status packets. The decoder: the same packets (and CRC errors) whether the bytes come in one read or
// in pieces, and each packet it returns encodes back to bytes that decode to it alone. The backend: set up, Sync
// Read and Sync Write against a bus that answers with the fuzzer's bytes end in a TransportError or in finite
// positions and velocities, never anything else.

#include <cmath>

#include "fuzz_support.hpp"
#include "gazelab/hw/dynamixel.hpp"
#include "gazelab/hw/serial_backends.hpp"

namespace {

using namespace gazelab;
namespace dxl = gazelab::dynamixel;

bool same(const dxl::Packet& a, const dxl::Packet& b) {
  return a.id == b.id && a.instruction == b.instruction && a.params == b.params;
}

void decoder(std::span<const std::uint8_t> data) {
  dxl::Decoder pieces;
  std::vector<dxl::Packet> got;
  for (auto c : fuzz::chunks(data)) {
    for (auto& p : pieces.feed(c)) got.push_back(std::move(p));
  }
  // chunks() spends the first byte on the sizes: the whole stream is data[1:].
  dxl::Decoder rest;
  const auto want = rest.feed(data.empty() ? data : data.subspan(1));
  fuzz::check(got.size() == want.size(), "Dynamixel: split reads change the number of packets decoded");
  for (size_t i = 0; i < got.size(); ++i) fuzz::check(same(got[i], want[i]), "Dynamixel: split reads change a packet");
  fuzz::check(pieces.crc_errors() == rest.crc_errors(), "Dynamixel: split reads change the CRC errors counted");
  for (const auto& p : want) {
    dxl::Decoder again;
    const auto back = again.feed(dxl::packet(p.id, p.instruction, p.params));
    fuzz::check(back.size() == 1 && same(back[0], p) && again.pending() == 0,
                "Dynamixel: a decoded packet does not encode back to itself");
  }
}

void backend(std::span<const std::uint8_t> data) {
  static const fuzz::ShippedRig shipped = fuzz::shipped_rig("babybot_dynamixel.yaml");
  const auto& a = shipped.rig.actuators;
  auto line = std::make_unique<fuzz::ScriptedLine>(data);
  fuzz::ScriptedLine& l = *line;
  fuzz::only_transport_errors(
      [&] {
        DynamixelBackend b(std::move(line), a.joints, shipped.limits, a.baud, std::chrono::milliseconds(1));
        std::vector<JointCommand> turn;
        for (const auto& j : a.joints) turn.push_back({j.joint, CommandMode::velocity, 0.1});
        while (!l.gone()) {
          fuzz::read_finite(b, "Dynamixel");
          b.write(turn);
        }
      },
      "DynamixelBackend");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return fuzz::decoder_or_backend(data, size, decoder, backend);
}
