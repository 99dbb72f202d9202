// VISCA replies. The decoder: the same replies (and counts of discarded and malformed bytes' packets) whether the
// bytes come in one read or in pieces. The backend: Address Set, IF_Clear, the position inquiries, commands and Cancel
// against cameras that answer with the fuzzer's bytes end in a TransportError or in finite positions, never in
// anything else.

#include <cmath>

#include "fuzz_support.hpp"
#include "gazelab/hw/serial_backends.hpp"
#include "gazelab/hw/visca.hpp"

namespace {

using namespace gazelab;

bool same(const visca::Reply& a, const visca::Reply& b) {
  return a.kind == b.kind && a.camera == b.camera && a.socket == b.socket && a.error == b.error &&
         a.next_address == b.next_address && a.data == b.data;
}

void decoder(std::span<const std::uint8_t> data) {
  visca::Decoder pieces, whole;
  std::vector<visca::Reply> got;
  for (auto c : fuzz::chunks(data)) {
    for (auto& r : pieces.feed(c)) got.push_back(std::move(r));
  }
  const auto want = whole.feed(data.empty() ? data : data.subspan(1));
  fuzz::check(got.size() == want.size(), "VISCA: split reads change the number of replies decoded");
  for (size_t i = 0; i < got.size(); ++i) fuzz::check(same(got[i], want[i]), "VISCA: split reads change a reply");
  fuzz::check(pieces.discarded() == whole.discarded() && pieces.malformed() == whole.malformed() &&
                  pieces.pending() == whole.pending(),
              "VISCA: split reads change what is discarded or malformed");
  for (const auto& r : want)
    fuzz::check(r.camera >= 0 && r.camera <= 7, "VISCA: a reply from camera " + std::to_string(r.camera));
}

void backend(std::span<const std::uint8_t> data) {
  static const fuzz::ShippedRig shipped = fuzz::shipped_rig("ptz_visca.yaml");
  const auto& a = shipped.rig.actuators;
  auto line = std::make_unique<fuzz::ScriptedLine>(data);
  fuzz::ScriptedLine& l = *line;
  fuzz::only_transport_errors(
      [&] {
        ViscaBackend b(std::move(line), a.joints, shipped.limits, a.baud, std::chrono::milliseconds(1));
        std::vector<JointCommand> move;
        for (const auto& j : a.joints) move.push_back({j.joint, CommandMode::position, 0.05});
        for (int round = 0; !l.gone(); ++round) {
          fuzz::read_finite(b, "VISCA");
          b.write(move);
          if (round % 3 == 2) b.stop();
        }
      },
      "ViscaBackend");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return fuzz::decoder_or_backend(data, size, decoder, backend);
}
