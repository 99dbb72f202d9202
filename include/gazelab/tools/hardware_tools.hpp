#pragma once
// gazelab hw: probe a rig's board without moving anything, and jog one joint through the safety layer.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>

#include "gazelab/core/joint.hpp"
#include "gazelab/scenario/connection.hpp"

namespace gazelab {

// Opens the rig's port and asks the board what it can tell (Maestro: errors and positions; the Mini SSC II never
// answers). Writes a report to out; throws TransportError or ConfigError.
void probe_rig(const Rig& rig, const std::filesystem::path& urdf, std::ostream& out);

// Ramps one joint to deg at its URDF speed through SafeActuators, then holds it. On a one-way board the other
// mapped joints are held at 0 deg, the pose it must assume. A non-finite or absurd angle is a ConfigError before
// anything is sent; an interrupt, or a ramp that overruns its time, stops the joint and returns false.
bool jog_joint(const Rig& rig, const std::filesystem::path& urdf, const JointName& joint, double deg, std::ostream& out,
               const std::atomic<bool>* interrupt = nullptr);

}  // namespace gazelab
