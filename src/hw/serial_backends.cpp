#include "gazelab/hw/serial_backends.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "gazelab/core/units.hpp"

namespace gazelab {
namespace {

double interpolate(const std::vector<std::pair<double, double>>& table, double x, bool inverse) {
  auto key = [&](const std::pair<double, double>& e) { return inverse ? e.second : e.first; };
  auto val = [&](const std::pair<double, double>& e) { return inverse ? e.first : e.second; };
  if (x <= key(table.front())) return val(table.front());
  if (x >= key(table.back())) return val(table.back());
  for (size_t i = 1; i < table.size(); ++i)
    if (x <= key(table[i])) {
      const double u = (x - key(table[i - 1])) / (key(table[i]) - key(table[i - 1]));
      return val(table[i - 1]) + u * (val(table[i]) - val(table[i - 1]));
    }
  return val(table.back());
}

}  // namespace

double JointCalibration::to_device(double angle_rad) const {
  const double deg = rad2deg(angle_rad);
  if (!table.empty()) return interpolate(table, deg, false);
  return neutral + direction * per_degree * deg;
}

double JointCalibration::to_joint(double value) const {
  if (!table.empty()) return deg2rad(interpolate(table, value, true));
  return deg2rad((value - neutral) / (direction * per_degree));
}

SerialServoBackend::SerialServoBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                                       std::vector<JointCapabilities> limits, double device_min, double device_max)
    : transport_(std::move(transport)), device_min_(device_min), device_max_(device_max) {
  for (const auto& cal : joints) {
    auto it = std::find_if(limits.begin(), limits.end(), [&](const auto& c) { return c.joint == cal.joint; });
    if (it == limits.end()) throw std::invalid_argument("no limits for joint " + cal.joint + " in the head's URDF");
    if (cal.table.size() == 1) throw std::invalid_argument("a calibration table needs at least two entries");
    for (size_t i = 1; i < cal.table.size(); ++i)
      if (!(cal.table[i].first > cal.table[i - 1].first) ||
          (cal.table[i].second - cal.table[i - 1].second) * (cal.table.back().second - cal.table.front().second) <= 0)
        throw std::invalid_argument("the calibration table of " + cal.joint + " must be monotonic");
    Joint j{cal, *it};
    j.caps.resolution = deg2rad(1.0 / std::abs(cal.per_degree));
    j.caps.position_mode = true;
    j.caps.velocity_mode = false;
    joints_.push_back(j);
  }
}

SerialServoBackend::Joint& SerialServoBackend::joint(const JointName& role) {
  for (auto& j : joints_)
    if (j.cal.joint == role) return j;
  throw std::invalid_argument("the rig maps no channel to joint " + role);
}

int SerialServoBackend::device_value(const Joint& j, double angle) const {
  const double q = std::clamp(angle, j.caps.min_position, j.caps.max_position);
  return static_cast<int>(std::lround(std::clamp(j.cal.to_device(q), device_min_, device_max_)));
}

std::vector<JointCapabilities> SerialServoBackend::capabilities() const {
  std::vector<JointCapabilities> out;
  for (const auto& j : joints_) out.push_back(j.caps);
  return out;
}

std::vector<JointState> SerialServoBackend::read() {
  // A one-way board cannot tell where its servos are: report what was commanded.
  std::vector<JointState> out;
  for (const auto& j : joints_) out.push_back({j.cal.joint, j.commanded, 0.0});
  return out;
}

void SerialServoBackend::stop() {
  // Hobby servos hold the last pulse width: re-send it so the board holds where it was told to be.
  std::vector<JointCommand> hold;
  for (const auto& j : joints_)
    if (j.sent) hold.push_back({j.cal.joint, CommandMode::position, j.commanded});
  write(hold);
}

MiniSscBackend::MiniSscBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                               std::vector<JointCapabilities> limits)
    : SerialServoBackend(std::move(transport), std::move(joints), std::move(limits), 0.0, 254.0) {
  for (const auto& j : joints_)
    if (j.cal.channel < 0 || j.cal.channel > 254) throw std::invalid_argument("Mini SSC servo numbers are 0..254");
}

void MiniSscBackend::write(const std::vector<JointCommand>& commands) {
  std::vector<std::uint8_t> bytes;
  for (const auto& c : commands) {
    if (c.mode != CommandMode::position) throw std::invalid_argument("the Mini SSC takes position commands only");
    Joint& j = joint(c.joint);
    const int v = device_value(j, c.value);
    const auto packet = mini_ssc_packet(j.cal.channel, v);
    bytes.insert(bytes.end(), packet.begin(), packet.end());
    j.commanded = j.cal.to_joint(v);
    j.sent = true;
  }
  if (!bytes.empty()) transport_->write(bytes);
  packets_sent_ += static_cast<long>(bytes.size() / 3);
}

MaestroBackend::MaestroBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                               std::vector<JointCapabilities> limits, std::optional<int> device)
    // Pulse widths the Maestro accepts by default: 992..2000 us is its default range, 500..2500 its widest.
    : SerialServoBackend(std::move(transport), std::move(joints), std::move(limits), 500.0, 2500.0), device_(device) {}

void MaestroBackend::write(const std::vector<JointCommand>& commands) {
  std::vector<std::uint8_t> bytes;
  for (const auto& c : commands) {
    if (c.mode != CommandMode::position) throw std::invalid_argument("the Maestro backend takes position commands");
    Joint& j = joint(c.joint);
    const double us = std::clamp(j.cal.to_device(std::clamp(c.value, j.caps.min_position, j.caps.max_position)),
                                 device_min_, device_max_);
    const int quarter = static_cast<int>(std::lround(4.0 * us));
    const auto packet = maestro::set_target(j.cal.channel, quarter, device_);
    bytes.insert(bytes.end(), packet.begin(), packet.end());
    j.commanded = j.cal.to_joint(quarter / 4.0);
    j.sent = true;
  }
  if (!bytes.empty()) transport_->write(bytes);
  packets_sent_ += static_cast<long>(commands.size());
}

std::vector<JointState> MaestroBackend::read() {
  std::vector<JointState> out;
  for (const auto& j : joints_) {
    transport_->write(maestro::get_position(j.cal.channel, device_));
    const auto reply = transport_->read(2, std::chrono::milliseconds(200));
    if (reply.size() != 2) throw TransportError(transport_->describe() + ": no answer to Get Position");
    const int quarter = reply[0] | (reply[1] << 8);
    out.push_back({j.cal.joint, quarter == 0 ? j.commanded : j.cal.to_joint(quarter / 4.0), 0.0});
  }
  return out;
}

void MaestroBackend::set_speed(const JointName& role, int speed) {
  transport_->write(maestro::set_speed(joint(role).cal.channel, speed, device_));
}

std::uint16_t MaestroBackend::errors() {
  transport_->write(maestro::get_errors(device_));
  const auto reply = transport_->read(2, std::chrono::milliseconds(200));
  if (reply.size() != 2) throw TransportError(transport_->describe() + ": no answer to Get Errors");
  return static_cast<std::uint16_t>(reply[0] | (reply[1] << 8));
}

EmulatorThread::EmulatorThread(Kind kind, std::unique_ptr<PtyTransport> device, int maestro_device)
    : kind_(kind), device_(std::move(device)), maestro_(24, maestro_device) {
  thread_ = std::thread(&EmulatorThread::loop, this);
}

EmulatorThread::~EmulatorThread() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void EmulatorThread::loop() {
  auto last = std::chrono::steady_clock::now();
  while (!stop_) {
    std::vector<std::uint8_t> bytes;
    try {
      bytes = device_->read(64, std::chrono::milliseconds(2));
    } catch (const TransportError&) {
      return;  // the host end closed: the device is unplugged
    }
    std::vector<std::uint8_t> reply;
    {
      std::lock_guard lock(mutex_);
      const auto now = std::chrono::steady_clock::now();
      maestro_.advance(std::chrono::duration<double>(now - last).count());
      last = now;
      for (std::uint8_t b : bytes) {
        if (kind_ == Kind::mini_ssc) {
          mini_ssc_.feed(b);
        } else {
          const auto r = maestro_.feed(b);
          reply.insert(reply.end(), r.begin(), r.end());
        }
      }
    }
    if (!reply.empty()) {
      try {
        device_->write(reply);
      } catch (const TransportError&) {
        return;
      }
    }
  }
}

std::optional<int> EmulatorThread::mini_ssc_position(int servo) const {
  std::lock_guard lock(mutex_);
  return mini_ssc_.position(servo);
}
int EmulatorThread::maestro_target(int channel) const {
  std::lock_guard lock(mutex_);
  return maestro_.target(channel);
}
int EmulatorThread::maestro_position(int channel) const {
  std::lock_guard lock(mutex_);
  return maestro_.position(channel);
}
long EmulatorThread::packets() const {
  std::lock_guard lock(mutex_);
  return mini_ssc_.packets();
}

}  // namespace gazelab
