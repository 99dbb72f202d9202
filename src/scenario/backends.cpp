#include "backends.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "gazelab/core/error.hpp"
#include "gazelab/hw/byte_transport.hpp"
#include "gazelab/hw/line_faults.hpp"
#include "gazelab/hw/serial_backends.hpp"
#include "gazelab/hw/urdf_limits.hpp"

namespace gazelab::detail {
namespace {

std::unique_ptr<ByteTransport> open_line(const Rig& rig, SerialConnection& c, std::uint64_t seed) {
  if (!rig.actuators.emulated()) return open_serial_port(rig.actuators.port, rig.actuators.baud);
  auto pty = PtyPair::open();
  c.line = pty.host.get();
  c.board = emulate_board(rig, std::move(pty.device), rig.actuators.baud);
  if (rig.actuators.faults.empty()) return std::move(pty.host);
  auto faulty = std::make_unique<FaultyTransport>(std::move(pty.host), rig.actuators.faults, seed);
  c.faults = faulty.get();
  return faulty;
}

// Opens the board's line and puts the backend make_backend builds on it.
template <class Make>
auto on_line(Make make_backend) {
  return [make_backend](const Rig& rig, const std::vector<JointCapabilities>& limits, std::uint64_t seed) {
    SerialConnection c;
    c.backend = make_backend(open_line(rig, c, seed), rig, limits);
    c.backend->set_retries(rig.actuators.retries);
    return c;
  };
}

std::vector<ActuatorBackend> build_backends() {
  std::vector<ActuatorBackend> b;
  b.push_back({.name = "sim", .summary = "the simulated head's drives", .simulated = true});
  b.push_back({.name = "minissc",
               .summary = "Mini SSC II: one-way, 0xFF servo position, ticks 0..254",
               .max_channel = 254,
               .min_value = 0,
               .max_value = 254,
               .neutral = 127,
               .per_degree = 1.0 / 0.37,
               .bauds = {2400, 9600},
               .drives_simulation = true,
               .emulator = EmulatorThread::Kind::mini_ssc,
               .connect = on_line([](auto line, const Rig& rig, const auto& limits) {
                 return std::make_unique<MiniSscBackend>(std::move(line), rig.actuators.joints, limits);
               })});
  b.push_back({.name = "maestro",
               .summary = "Pololu Maestro: compact or Pololu protocol, microseconds, positions read back",
               .max_channel = 23,
               .min_value = 500,
               .max_value = 2500,
               .neutral = 1500,
               .per_degree = 10.0,
               .device_numbers = true,
               .drives_simulation = true,
               .emulator = EmulatorThread::Kind::maestro,
               .connect = on_line([](auto line, const Rig& rig, const auto& limits) {
                 return std::make_unique<MaestroBackend>(std::move(line), rig.actuators.joints, limits,
                                                         rig.actuators.device);
               })});
  b.push_back({.name = "dynamixel",
               .summary = "Dynamixel Protocol 2.0, X series in velocity mode: Sync Write rates, Sync Read encoders",
               .max_channel = dynamixel::kMaxId,
               .min_value = -1048575,  // offset: Present Position (ticks, multi-turn) at 0 deg
               .max_value = 1048575,
               .neutral = 2048,  // the middle of a turn
               .per_degree = dynamixel::kTicksPerRev / 360.0,
               .channel_key = "id",
               .neutral_key = "offset",
               .tables = false,
               .bauds = {9600, 57600, 115200, 1000000, 2000000, 3000000, 4000000, 4500000},  // Baud Rate (8) 0..7
               .watchdog = true,
               .drives_simulation = true,
               .emulator = EmulatorThread::Kind::dynamixel,
               .connect = on_line([](auto line, const Rig& rig, const auto& limits) {
                 return std::make_unique<DynamixelBackend>(
                     std::move(line), rig.actuators.joints, limits, rig.actuators.baud, std::chrono::milliseconds(0),
                     std::chrono::milliseconds(std::lround(rig.actuators.watchdog_ms)));
               })});
  b.push_back({.name = "visca",
               .summary = "Sony VISCA PTZ cameras (EVI-D70) daisy-chained on one line: pan-tilt absolute at a speed, "
                          "zoom direct, position inquiries",
               .min_channel = 1,
               .max_channel = visca::kMaxCameras,
               .min_value = -32768,  // offset: the camera's position (counts) at 0 deg
               .max_value = 32767,
               .neutral = 0,
               .per_degree = visca::kCountsPerDegree,
               .channel_key = "camera",
               .neutral_key = "offset",
               .tables = false,
               .axes = true,
               .bauds = {9600},  // the D70's RS-232 rate
               .drives_simulation = true,
               .emulator = EmulatorThread::Kind::visca,
               .connect = on_line([](auto line, const Rig& rig, const auto& limits) {
                 // An emulator answers when the scheduler lets it run: on a busy machine that can take longer than
                 // a camera ever does, so an emulated line waits up to 2 s; a real one the line's and the camera's
                 // time.
                 const auto timeout = std::chrono::milliseconds(rig.actuators.emulated() ? 2000 : 0);
                 return std::make_unique<ViscaBackend>(std::move(line), rig.actuators.joints, limits,
                                                       rig.actuators.baud, timeout);
               })});
  return b;
}

template <class T>
const T& named(const std::vector<T>& list, const std::string& name, const char* kind) {
  if (const T* e = find_named(list, name)) return *e;
  throw std::invalid_argument(std::string("unknown ") + kind + " '" + name + "' (known: " + names_of(list) + ")");
}

}  // namespace

const std::vector<ActuatorBackend>& actuator_backends() {
  static const std::vector<ActuatorBackend> b = build_backends();
  return b;
}

const std::vector<CameraSource>& camera_sources() {
  static const std::vector<CameraSource> c{
      {.name = "sim", .summary = "the simulated head's cameras, rendered off-screen", .simulated = true},
      {.name = "v4l2", .summary = "V4L2 devices", .devices = true, .list_key = "devices"},
      {.name = "video", .summary = "video files or image sequences (%06d.png)", .list_key = "files"}};
  return c;
}

}  // namespace gazelab::detail

namespace gazelab {

std::unique_ptr<EmulatorThread> emulate_board(const Rig& rig, std::unique_ptr<PtyTransport> device, int visca_baud) {
  const auto kind = detail::actuator_backend(rig.actuators.type).emulator;
  if (!kind)
    throw ConfigError(rig.file.string(), rig.actuators.line, "actuators.type",
                      "the " + rig.actuators.type + " backend has no emulator");
  if (*kind == EmulatorThread::Kind::dynamixel) {
    std::vector<int> ids;  // a bus of exactly the servos the rig maps
    for (const auto& j : rig.actuators.joints) ids.push_back(j.channel);
    return std::make_unique<EmulatorThread>(std::move(device), dynamixel::Bus(ids));
  }
  if (*kind == EmulatorThread::Kind::visca) {
    int cameras = 1;  // a daisy chain numbers its cameras 1..n: as many as the highest address the rig maps
    for (const auto& j : rig.actuators.joints) cameras = std::max(cameras, j.channel);
    return std::make_unique<EmulatorThread>(std::move(device), visca::Chain(cameras), visca_baud);
  }
  return std::make_unique<EmulatorThread>(*kind, std::move(device), rig.actuators.device.value_or(12));
}

SerialConnection connect_rig(const Rig& rig, const std::filesystem::path& urdf, std::uint64_t seed) {
  if (rig.actuators.simulated()) throw ConfigError(rig.file.string(), 0, "actuators", "the sim rig has no board");
  return detail::actuator_backend(rig.actuators.type).connect(rig, capabilities_of(read_urdf_limits(urdf)), seed);
}

}  // namespace gazelab

namespace gazelab::detail {

const ActuatorBackend& actuator_backend(const std::string& name) {
  return named(actuator_backends(), name, "actuator backend");
}
const CameraSource& camera_source(const std::string& name) { return named(camera_sources(), name, "camera source"); }

}  // namespace gazelab::detail
