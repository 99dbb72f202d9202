#pragma once
// gazelab hw: probe a rig's board without moving anything, and jog one joint through the safety layer.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>

#include "gazelab/core/joint.hpp"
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

// Opens the rig's port and asks the board what it can tell (Maestro: errors and positions; the Mini SSC II never
// answers). Writes a report to out; throws TransportError or ConfigError.
void probe_rig(const Rig& rig, const std::filesystem::path& urdf, std::ostream& out);

// Ramps one joint to deg at its URDF speed through SafeActuators, then holds it. On a one-way board the other
// mapped joints are held at 0 deg, the pose it must assume. A non-finite or absurd angle is a ConfigError before
// anything is sent; an interrupt, or a ramp that overruns its time, stops the joint and returns false.
bool jog_joint(const Rig& rig, const std::filesystem::path& urdf, const JointName& joint, double deg, std::ostream& out,
               const std::atomic<bool>* interrupt = nullptr);

}  // namespace gazelab
