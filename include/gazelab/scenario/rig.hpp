#pragma once
// A rig file: where commands go and where images come from (the backend switch).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/hw/line_faults.hpp"
#include "gazelab/hw/serial_backends.hpp"

namespace gazelab {

struct ActuatorRig {
  std::string type = "sim";        // a registered actuator backend: sim | minissc | maestro
  bool simulated() const;          // the simulator's drives
  bool drives_simulation() const;  // its emulator can stand in for the simulated head's drives
  std::string port;                // a serial device, or "emulated": the board's emulator on a pseudo-terminal
  int baud = 9600;
  std::optional<int> device;      // Maestro: the Pololu-protocol device number (none: compact protocol)
  double update_period = 0.0225;  // s between command rounds on the line (9 servos at 9600 baud)
  std::vector<JointCalibration> joints;
  std::vector<LineFault> faults;  // injected between the backend and an emulated line (tests of what goes wrong)
  int retries = 2;                // a request whose answer was lost or garbled is sent again this often
  double watchdog_ms = 100;       // a bus whose servos stop by themselves when the host falls silent (0: off)
  double stale_after_ms = 80;     // the safety layer holds the joints and stops the backend after this long without
                                  // a command (every backend)
  int line = 0;                   // where the file names the backend
  int joints_line = 0;            // where it maps the joints
  bool emulated() const { return port == "emulated"; }
};

struct CameraRig {
  std::string type = "sim";          // a registered camera source: sim | v4l2 | video
  bool simulated() const;            // rendered by the simulator (the loop runs in lockstep)
  bool devices() const;              // devices (V4L2), not files
  std::vector<std::string> sources;  // v4l2 devices or video files / image sequences, in the head's camera order
  int line = 0;
};

struct Rig {
  std::filesystem::path file;
  std::string head;  // the head this rig wires (for gazelab hw); empty: not said
  ActuatorRig actuators;
  CameraRig cameras;
};

// Throws ConfigError naming file, line and key.
Rig load_rig(const std::filesystem::path& file);

// The rig as YAML, every default filled in, written from the same descriptions that read it.
std::string to_yaml(const Rig& rig);

}  // namespace gazelab
