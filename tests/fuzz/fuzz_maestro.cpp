// Maestro replies: whatever the board answers to Get Position and Get Errors, the backend reads finite joint angles
// or says the answer is missing (TransportError); nothing else escapes.

#include <cmath>

#include "fuzz_support.hpp"
#include "gazelab/hw/serial_backends.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace gazelab;
  static const fuzz::ShippedRig shipped = fuzz::shipped_rig("uc9_maestro.yaml");
  const auto& a = shipped.rig.actuators;
  for (const std::optional<int> device : {a.device, std::optional<int>(12)}) {
    auto line = std::make_unique<fuzz::ScriptedLine>(std::span(data, size));
    fuzz::ScriptedLine& l = *line;
    MaestroBackend backend(std::move(line), a.joints, shipped.limits, device);
    fuzz::only_transport_errors(
        [&] {
          while (!l.gone()) {
            for (const auto& s : backend.read())
              fuzz::check(std::isfinite(s.position) && s.velocity == 0.0, "Maestro: " + s.joint + " read as no angle");
            backend.errors();
          }
        },
        "MaestroBackend");
  }
  return 0;
}
