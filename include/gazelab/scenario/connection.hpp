#pragma once
// A rig's serial board opened through the backends' registry: the backend on its line, its emulator, its faults.

#include <cstdint>
#include <filesystem>
#include <memory>

#include "gazelab/scenario/rig.hpp"

namespace gazelab {

// A rig's serial board, opened: the backend on its line, and the emulator when the port is "emulated".
struct SerialConnection {
  std::unique_ptr<EmulatorThread> board;
  std::unique_ptr<SerialServoBackend> backend;
  const PtyTransport* line = nullptr;  // an emulated line's host end (the backend owns it)
  FaultyTransport* faults = nullptr;   // the rig's injected faults, between the backend and the line, if any
};
// Limits come from the head's URDF. Throws ConfigError for the sim rig, TransportError for a port that fails. seed:
// which bits the rig's injected faults flip.
SerialConnection connect_rig(const Rig& rig, const std::filesystem::path& urdf, std::uint64_t seed = 1);

// The emulator of a rig's board, on the device end of a pty, as a rig with port: emulated gets it: a Dynamixel bus
// of exactly the servos the rig maps, a VISCA chain of as many cameras as the highest address it maps (its replies
// as a line at visca_baud brings them; 0: at once), a Mini SSC or a Maestro. ConfigError for a backend without one.
std::unique_ptr<EmulatorThread> emulate_board(const Rig& rig, std::unique_ptr<PtyTransport> device, int visca_baud);

}  // namespace gazelab
