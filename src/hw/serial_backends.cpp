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

double JointCalibration::to_device_rate(double rad_per_s) const { return direction * per_degree * rad2deg(rad_per_s); }

double JointCalibration::to_joint_rate(double per_s) const { return deg2rad(per_s / (direction * per_degree)); }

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

namespace {

std::string id_text(int id) { return "ID " + std::to_string(id); }

}  // namespace

DynamixelBackend::DynamixelBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                                   std::vector<JointCapabilities> limits, int baud,
                                   std::chrono::milliseconds reply_timeout)
    // Goal Velocity's widest range (Velocity Limit is 0..1023); each servo's own limit is read below.
    : SerialServoBackend(std::move(transport), std::move(joints), std::move(limits), -1023, 1023),
      reply_timeout_(reply_timeout) {
  using namespace dynamixel;
  if (baud <= 0) throw std::invalid_argument("a Dynamixel bus needs a baud rate");
  if (reply_timeout_.count() <= 0) {
    // The longest reply: one status packet of 8 data bytes (19 bytes, more with stuffing) for every joint.
    const double wire = 10.0 * 24.0 * static_cast<double>(std::max<size_t>(joints_.size(), 1)) / baud;
    reply_timeout_ = std::chrono::milliseconds(20 + static_cast<long>(std::ceil(2000.0 * wire)));
  }
  for (auto& j : joints_) {
    if (j.cal.channel < 0 || j.cal.channel > kMaxId) throw std::invalid_argument("Dynamixel IDs are 0..252");
    if (!j.cal.table.empty())
      throw std::invalid_argument("joint " + j.cal.joint + ": a Dynamixel calibration is linear (no table)");
    for (const auto& other : joints_)
      if (&other != &j && other.cal.channel == j.cal.channel)
        throw std::invalid_argument("joints " + j.cal.joint + " and " + other.cal.joint + " share " +
                                    id_text(j.cal.channel));
    j.caps.position_mode = false;  // velocity mode: positions are read, never commanded
    j.caps.velocity_mode = true;
    j.caps.speed_mode = false;
  }
  // Torque off (EEPROM is writable only then), velocity mode, no motion, torque on; then the Velocity Limit.
  for (const auto& j : joints_) {
    const auto id = static_cast<std::uint8_t>(j.cal.channel);
    const std::uint8_t off = 0, mode = kVelocityMode, on = 1;
    const auto zero = le32(0);
    transact(dynamixel::write(id, kTorqueEnable, std::span(&off, 1)), {id}, 0, "Torque Enable off");
    transact(dynamixel::write(id, kOperatingMode, std::span(&mode, 1)), {id}, 0, "Operating Mode = velocity");
    transact(dynamixel::write(id, kGoalVelocity, zero), {id}, 0, "Goal Velocity = 0");
    transact(dynamixel::write(id, kTorqueEnable, std::span(&on, 1)), {id}, 0, "Torque Enable on");
    const auto reply = transact(dynamixel::read(id, kVelocityLimit, 4), {id}, 4, "Read Velocity Limit");
    limit_.push_back(std::clamp(int32_at(reply[0].data(), 0), 0, 1023));
    goal_.push_back(0);
  }
}

DynamixelBackend::~DynamixelBackend() {
  // Velocity mode keeps turning at the last rate: whatever ends the program, the servos are told to stand still.
  try {
    std::fill(goal_.begin(), goal_.end(), 0);
    if (!goal_.empty()) send_goals();
  } catch (const std::exception&) {
  }
}

std::vector<dynamixel::Packet> DynamixelBackend::transact(const dynamixel::Bytes& request,
                                                          const std::vector<std::uint8_t>& ids, size_t data_bytes,
                                                          const char* what) {
  using namespace dynamixel;
  transport_->write(request);
  Decoder decoder;
  std::vector<Packet> got;
  const size_t packet_bytes = 11 + data_bytes;  // unstuffed: the least each answer takes on the wire
  const auto deadline = std::chrono::steady_clock::now() + reply_timeout_;
  while (got.size() < ids.size()) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    const size_t want = (ids.size() - got.size()) * packet_bytes;
    const size_t need = want > decoder.pending() ? want - decoder.pending() : 1;
    const auto bytes = left.count() > 0 ? transport_->read(need, left) : std::vector<std::uint8_t>{};
    const long crc_before = decoder.crc_errors();
    for (auto& p : decoder.feed(bytes))
      if (p.is_status()) got.push_back(std::move(p));  // (not our own request echoed on a half-duplex line)
    crc_errors_ += decoder.crc_errors() - crc_before;
    if (decoder.crc_errors() > crc_before)
      throw TransportError(transport_->describe() + ": " + what + ": a status packet with a bad CRC");
    if (bytes.empty() && std::chrono::steady_clock::now() >= deadline) {
      const std::uint8_t missing = ids[got.size()];
      throw TransportError(transport_->describe() + ": " + what + ": no answer from " + id_text(missing) + " within " +
                           std::to_string(reply_timeout_.count()) + " ms");
    }
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    const Packet& p = got[i];
    std::string where = transport_->describe() + ": " + what + ": " + id_text(ids[i]);
    if (p.id != ids[i]) throw TransportError(where + ": the answer came from " + id_text(p.id));
    if (p.params.empty()) throw TransportError(where + ": a status packet without its error byte");
    if (p.error() & 0x7F) throw TransportError(where + " answered " + error_name(p.error()));
    if (p.error() & kAlert)
      throw TransportError(where + " raised its hardware alert (see Hardware Error Status, address 70)");
    if (p.data().size() != data_bytes)
      throw TransportError(where + ": " + std::to_string(p.data().size()) + " data bytes instead of " +
                           std::to_string(data_bytes));
  }
  return got;
}

void DynamixelBackend::send_goals() {
  std::vector<std::pair<std::uint8_t, dynamixel::Bytes>> entries;
  for (size_t i = 0; i < joints_.size(); ++i) {
    const auto v = dynamixel::le32(goal_[i]);
    entries.push_back({static_cast<std::uint8_t>(joints_[i].cal.channel), dynamixel::Bytes(v.begin(), v.end())});
  }
  transport_->write(dynamixel::sync_write(dynamixel::kGoalVelocity, 4, entries));
  ++packets_sent_;
}

void DynamixelBackend::write(const std::vector<JointCommand>& commands) {
  for (const auto& c : commands) {
    if (c.mode != CommandMode::velocity)
      throw std::invalid_argument("the Dynamixel backend runs its servos in velocity mode: velocity commands only");
    Joint& j = joint(c.joint);
    const size_t i = static_cast<size_t>(&j - joints_.data());
    const double rate =
        j.caps.max_velocity > 0 ? std::clamp(c.value, -j.caps.max_velocity, j.caps.max_velocity) : c.value;
    const double units = j.cal.to_device_rate(rate) / dynamixel::kTicksPerSecondPerUnit;
    goal_[i] = static_cast<std::int32_t>(std::clamp<long>(std::lround(units), -limit_[i], limit_[i]));
    j.commanded = j.cal.to_joint_rate(goal_[i] * dynamixel::kTicksPerSecondPerUnit);
    j.sent = true;
  }
  if (!commands.empty()) send_goals();
}

std::vector<JointState> DynamixelBackend::read() {
  using namespace dynamixel;
  std::vector<std::uint8_t> ids;
  for (const auto& j : joints_) ids.push_back(static_cast<std::uint8_t>(j.cal.channel));
  const auto replies = transact(sync_read(kPresentVelocity, 8, ids), ids, 8, "Sync Read of Present Velocity/Position");
  std::vector<JointState> out;
  for (size_t i = 0; i < joints_.size(); ++i) {
    const auto& cal = joints_[i].cal;
    const auto data = replies[i].data();
    // (+ 0.0: a standing servo reads 0 rad/s, not -0 through a direction of -1)
    const double rate = cal.to_joint_rate(int32_at(data, 0) * kTicksPerSecondPerUnit) + 0.0;
    out.push_back({cal.joint, cal.to_joint(int32_at(data, 4)), rate});
  }
  return out;
}

void DynamixelBackend::stop() {
  for (auto& j : joints_) j.commanded = 0.0;
  std::fill(goal_.begin(), goal_.end(), 0);
  if (!goal_.empty()) send_goals();
}

std::int32_t DynamixelBackend::velocity_limit(const JointName& name) {
  return limit_.at(static_cast<size_t>(&joint(name) - joints_.data()));
}

EmulatorThread::EmulatorThread(Kind kind, std::unique_ptr<PtyTransport> device, int maestro_device)
    : kind_(kind), device_(std::move(device)), maestro_(24, maestro_device) {
  if (kind == Kind::dynamixel) throw std::invalid_argument("a Dynamixel emulator is built with its bus");
  thread_ = std::thread(&EmulatorThread::loop, this);
}

EmulatorThread::EmulatorThread(std::unique_ptr<PtyTransport> device, dynamixel::Bus bus)
    : kind_(Kind::dynamixel), device_(std::move(device)), dynamixel_(std::move(bus)) {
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
      // The first byte (or 2 ms of silence), then whatever else has arrived: a packet is answered when it is in.
      bytes = device_->read(1, std::chrono::milliseconds(2));
      if (!bytes.empty()) {
        const auto more = device_->read(255, std::chrono::milliseconds(0));
        bytes.insert(bytes.end(), more.begin(), more.end());
      }
    } catch (const TransportError&) {
      return;  // the host end closed: the device is unplugged
    }
    std::vector<std::uint8_t> reply;
    {
      std::lock_guard lock(mutex_);
      const auto now = std::chrono::steady_clock::now();
      maestro_.advance(std::chrono::duration<double>(now - last).count());
      dynamixel_.advance(std::chrono::duration<double>(now - last).count());
      last = now;
      if (kind_ == Kind::dynamixel) {
        reply = dynamixel_.feed(bytes);
      } else {
        for (std::uint8_t b : bytes) {
          if (kind_ == Kind::mini_ssc) {
            mini_ssc_.feed(b);
          } else {
            const auto r = maestro_.feed(b);
            reply.insert(reply.end(), r.begin(), r.end());
          }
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
  return kind_ == Kind::dynamixel ? dynamixel_.sync_writes() : mini_ssc_.packets();
}

std::optional<std::int32_t> EmulatorThread::dynamixel_goal_velocity(int id) const {
  std::lock_guard lock(mutex_);
  if (!dynamixel_.has(id) || !dynamixel_.torque(id)) return std::nullopt;
  return dynamixel_.goal_velocity(id);
}

void EmulatorThread::dynamixel_set_present(int id, std::int32_t position, std::int32_t velocity) {
  std::lock_guard lock(mutex_);
  dynamixel_.set_present(id, position, velocity);
}

std::optional<JointCommand> EmulatorThread::decoded_command(const JointCalibration& c) const {
  switch (kind_) {
    case Kind::mini_ssc:
      if (auto v = mini_ssc_position(c.channel)) return JointCommand{c.joint, CommandMode::position, c.to_joint(*v)};
      return std::nullopt;
    case Kind::maestro:
      if (const int quarter = maestro_target(c.channel); quarter != 0)  // 0: no pulses
        return JointCommand{c.joint, CommandMode::position, c.to_joint(quarter / 4.0)};
      return std::nullopt;
    case Kind::dynamixel:
      if (auto v = dynamixel_goal_velocity(c.channel))
        return JointCommand{c.joint, CommandMode::velocity, c.to_joint_rate(*v * dynamixel::kTicksPerSecondPerUnit)};
      return std::nullopt;
  }
  return std::nullopt;
}

void EmulatorThread::report_state(const JointCalibration& c, double position, double velocity) {
  if (kind_ != Kind::dynamixel) return;
  const double ticks = std::round(c.to_device(position));
  const double units = std::round(c.to_device_rate(velocity) / dynamixel::kTicksPerSecondPerUnit);
  auto to_int32 = [](double v) { return static_cast<std::int32_t>(std::clamp(v, -2147483648.0, 2147483647.0)); };
  std::lock_guard lock(mutex_);
  if (dynamixel_.has(c.channel)) dynamixel_.set_present(c.channel, to_int32(ticks), to_int32(units));
}

}  // namespace gazelab
