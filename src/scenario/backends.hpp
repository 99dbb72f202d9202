#pragma once
// The backends a rig file can name, each registered once: actuator backends (the simulator's drives, serial servo
// boards) with what their values mean and how a line to them is opened, and camera sources.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/scenario/connection.hpp"
#include "gazelab/scenario/rig.hpp"

namespace gazelab::detail {

struct ActuatorBackend {
  std::string name = {};
  std::string summary = {};
  bool simulated = false;  // the simulator's own drives: no line, no calibration
  // A serial board's channels and values: the lowest and highest channel, the value range, neutral and per-degree
  // defaults.
  int min_channel = 0, max_channel = 0;
  double min_value = 0, max_value = 0, neutral = 0, per_degree = 1;
  // What a rig calls a joint's channel and its neutral value (a Dynamixel: its ID and offset), and whether a joint
  // may give a calibration table (a non-linear map has no single rate for a velocity).
  std::string channel_key = "channel", neutral_key = "neutral";
  bool tables = true;
  // Each joint names which axis of its channel it is (pan, tilt or zoom: a PTZ camera's), so a channel is shared by
  // its axes; a zoom joint takes no calibration.
  bool axes = false;
  std::vector<int> bauds = {};  // the only rates it runs at (empty: any)
  bool device_numbers = false;
  bool watchdog = false;  // its servos take a bus watchdog (watchdog_ms)
  // Its emulator's decoded positions can drive the simulated head (hardware in the loop).
  bool drives_simulation = false;
  std::optional<EmulatorThread::Kind> emulator = std::nullopt;  // what answers on an emulated port
  // Opens the line (a real port, or the emulator on a pty, through the rig's faults if it has any: seed picks the
  // bits they flip) and the backend on it.
  std::function<SerialConnection(const Rig&, const std::vector<JointCapabilities>& limits, std::uint64_t seed)>
      connect = nullptr;
};

struct CameraSource {
  std::string name = {};
  std::string summary = {};
  bool simulated = false;     // the simulator renders them: lockstep
  bool devices = false;       // V4L2 devices (else files)
  std::string list_key = {};  // the key that lists one source per camera
};

// The entry of that name in a registered list, or none; and the list's names, for messages.
template <class T>
const T* find_named(const std::vector<T>& list, const std::string& name) {
  for (const auto& e : list)
    if (e.name == name) return &e;
  return nullptr;
}
template <class T>
std::string names_of(const std::vector<T>& list) {
  std::string names;
  for (const auto& e : list) names += (names.empty() ? "" : ", ") + e.name;
  return names;
}

const std::vector<ActuatorBackend>& actuator_backends();
const std::vector<CameraSource>& camera_sources();
const ActuatorBackend& actuator_backend(const std::string& name);  // std::invalid_argument for an unknown one
const CameraSource& camera_source(const std::string& name);

}  // namespace gazelab::detail
