#include "gazelab/hw/serial_backends.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <ostream>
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

long step_within(double value, double a, double b) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  // A limit within 1% of a step of a whole step is that step (a URDF's limits carry six decimals of radians).
  constexpr double kExact = 0.01;
  const long first = static_cast<long>(std::ceil(lo - kExact)), last = static_cast<long>(std::floor(hi + kExact));
  return std::clamp(std::lround(std::clamp(value, lo, hi)), first, std::max(first, last));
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

int SerialServoBackend::device_value(const Joint& j, double angle, double steps_per_unit) const {
  // The joint's limits as the device counts them, and within what the device takes.
  const double a = j.cal.to_device(j.caps.min_position), b = j.cal.to_device(j.caps.max_position);
  const double lo = std::max(std::min(a, b), device_min_), hi = std::min(std::max(a, b), device_max_);
  return static_cast<int>(
      step_within(steps_per_unit * j.cal.to_device(angle), steps_per_unit * lo, steps_per_unit * hi));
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
    const int quarter = device_value(j, c.value, 4.0);  // quarter-microseconds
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
    // An answer carries no checksum: one lost, or one outside the board's range, is asked for again.
    for (int attempt = 0;; ++attempt) {
      drain();
      transport_->write(maestro::get_position(j.cal.channel, device_));
      const auto reply = transport_->read(2, std::chrono::milliseconds(200));
      const int quarter = reply.size() == 2 ? reply[0] | (reply[1] << 8) : -1;
      const bool plausible = quarter == 0 || (quarter >= 4 * device_min_ && quarter <= 4 * device_max_);
      if (reply.size() == 2 && plausible) {
        out.push_back({j.cal.joint, quarter == 0 ? j.commanded : j.cal.to_joint(quarter / 4.0), 0.0});
        break;
      }
      count(reply.size() == 2 ? "implausible_replies" : "reply_timeouts");
      if (attempt >= retries_)
        throw TransportError(transport_->describe() + ": " +
                             (reply.size() == 2 ? "Get Position answered " + std::to_string(quarter) +
                                                      " quarter-microseconds, outside the board's range"
                                                : std::string("no answer to Get Position")) +
                             " (channel " + std::to_string(j.cal.channel) + ", " + std::to_string(attempt + 1) +
                             " tries)");
      count("retries");
    }
  }
  return out;
}

void MaestroBackend::set_speed(const JointName& role, int speed) {
  transport_->write(maestro::set_speed(joint(role).cal.channel, speed, device_));
}

void SerialServoBackend::drain() {
  for (int i = 0; i < 64; ++i) {
    const auto stale = transport_->read(4096, std::chrono::milliseconds(0));
    if (stale.empty()) return;
    count("stray_bytes", static_cast<long>(stale.size()));
  }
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
                                   std::chrono::milliseconds reply_timeout, std::chrono::milliseconds watchdog)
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
  if (watchdog.count() < 0 || watchdog.count() > 127 * 20)
    throw std::invalid_argument("a Dynamixel Bus Watchdog runs 0 (off) to 2540 ms");
  watchdog_units_ = static_cast<std::uint8_t>((watchdog.count() + 19) / 20);
  // Torque off (EEPROM is writable only then), velocity mode, no watchdog error, no motion, torque on, the
  // watchdog; then the Velocity Limit.
  for (const auto& j : joints_) {
    const auto id = static_cast<std::uint8_t>(j.cal.channel);
    const std::uint8_t off = 0, mode = kVelocityMode, on = 1;
    const auto zero = le32(0);
    transact(dynamixel::write(id, kTorqueEnable, std::span(&off, 1)), {id}, 0, "Torque Enable off");
    transact(dynamixel::write(id, kOperatingMode, std::span(&mode, 1)), {id}, 0, "Operating Mode = velocity");
    set_watchdog(id, 0);
    transact(dynamixel::write(id, kGoalVelocity, zero), {id}, 0, "Goal Velocity = 0");
    transact(dynamixel::write(id, kTorqueEnable, std::span(&on, 1)), {id}, 0, "Torque Enable on");
    if (watchdog_units_ > 0) set_watchdog(id, watchdog_units_);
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

namespace {

// An answer lost or garbled on its way: worth asking again, unlike a line that is gone or a servo that refuses.
struct LineGlitch : TransportError {
  using TransportError::TransportError;
};

}  // namespace

std::vector<dynamixel::Packet> DynamixelBackend::transact(const dynamixel::Bytes& request,
                                                          const std::vector<std::uint8_t>& ids, size_t data_bytes,
                                                          const char* what) {
  for (int attempt = 0;; ++attempt) {
    try {
      drain();  // late or doubled answers to earlier requests
      // Each try waits twice as long as the one before: a line that holds bytes up a while is ridden out.
      return transact_once(request, ids, data_bytes, what, reply_timeout_ * (1 << std::min(attempt, 4)));
    } catch (const LineGlitch& e) {
      if (attempt >= retries_)
        throw TransportError(std::string(e.what()) + " (" + std::to_string(attempt + 1) + " tries)");
      count("retries");
    }
  }
}

std::vector<dynamixel::Packet> DynamixelBackend::transact_once(const dynamixel::Bytes& request,
                                                               const std::vector<std::uint8_t>& ids, size_t data_bytes,
                                                               const char* what, std::chrono::milliseconds timeout) {
  using namespace dynamixel;
  transport_->write(request);
  Decoder decoder;
  std::vector<Packet> got;
  const size_t packet_bytes = 11 + data_bytes;  // unstuffed: the least each answer takes on the wire
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto glitch = [&](const char* counter, const std::string& why) {
    count(counter);
    return LineGlitch(transport_->describe() + ": " + what + ": " + why);
  };
  while (got.size() < ids.size()) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    const size_t want = (ids.size() - got.size()) * packet_bytes;
    const size_t need = want > decoder.pending() ? want - decoder.pending() : 1;
    const auto bytes = left.count() > 0 ? transport_->read(need, left) : std::vector<std::uint8_t>{};
    const long crc_before = decoder.crc_errors();
    for (auto& p : decoder.feed(bytes))
      if (p.is_status()) got.push_back(std::move(p));  // (not our own request echoed on a half-duplex line)
    crc_errors_ += decoder.crc_errors() - crc_before;
    if (decoder.crc_errors() > crc_before) throw glitch("crc_errors", "a status packet with a bad CRC");
    if (bytes.empty() && std::chrono::steady_clock::now() >= deadline)
      throw glitch("reply_timeouts",
                   "no answer from " + id_text(ids[got.size()]) + " within " + std::to_string(timeout.count()) + " ms");
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    const Packet& p = got[i];
    std::string where = transport_->describe() + ": " + what + ": " + id_text(ids[i]);
    if (p.id != ids[i]) throw glitch("unexpected_answers", id_text(ids[i]) + ": the answer came from " + id_text(p.id));
    if (p.params.empty())
      throw glitch("unexpected_answers", id_text(ids[i]) + ": a status packet without its error byte");
    // The servo found our request garbled: it did nothing, and may be asked again.
    if ((p.error() & 0x7F) == kCrcError)
      throw glitch("crc_errors_reported", id_text(ids[i]) + " answered " + error_name(p.error()));
    if (p.error() & 0x7F) throw TransportError(where + " answered " + error_name(p.error()));
    if (p.error() & kAlert)
      throw TransportError(where + " raised its hardware alert (see Hardware Error Status, address 70)");
    if (p.data().size() != data_bytes)
      throw glitch("unexpected_answers", id_text(ids[i]) + ": " + std::to_string(p.data().size()) +
                                             " data bytes instead of " + std::to_string(data_bytes));
  }
  return got;
}

void DynamixelBackend::set_watchdog(std::uint8_t id, std::uint8_t units) {
  transact(dynamixel::write(id, dynamixel::kBusWatchdog, std::span(&units, 1)), {id}, 0,
           units ? "Bus Watchdog" : "Bus Watchdog = 0 (clear)");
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
  if (rearm_ && !commands.empty()) {
    // After a stop the host may have been silent long enough for the watchdog to bite, and a servo in its error
    // takes no goal: cleared, and set again, before the next ones.
    rearm_ = false;
    for (const auto& j : joints_) {
      const auto id = static_cast<std::uint8_t>(j.cal.channel);
      set_watchdog(id, 0);
      set_watchdog(id, watchdog_units_);
    }
  }
  for (const auto& c : commands) {
    if (c.mode != CommandMode::velocity)
      throw std::invalid_argument("the Dynamixel backend runs its servos in velocity mode: velocity commands only");
    Joint& j = joint(c.joint);
    const size_t i = static_cast<size_t>(&j - joints_.data());
    const double rate =
        j.caps.max_velocity > 0 ? std::clamp(c.value, -j.caps.max_velocity, j.caps.max_velocity) : c.value;
    const double units = j.cal.to_device_rate(rate) / dynamixel::kTicksPerSecondPerUnit;
    const double top = j.caps.max_velocity > 0
                           ? std::abs(j.cal.to_device_rate(j.caps.max_velocity)) / dynamixel::kTicksPerSecondPerUnit
                           : static_cast<double>(limit_[i]);
    goal_[i] = static_cast<std::int32_t>(std::clamp<long>(step_within(units, -top, top), -limit_[i], limit_[i]));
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
  rearm_ = watchdog_units_ > 0;
}

std::int32_t DynamixelBackend::velocity_limit(const JointName& name) {
  return limit_.at(static_cast<size_t>(&joint(name) - joints_.data()));
}

namespace {

using visca::Reply;

// What a socket holds, as the backend keeps count of it.
constexpr int kPanTiltUse = 1, kZoomUse = 2;
// A camera's axes, in the order Camera::joint keeps them.
constexpr std::size_t kPanSlot = 0, kTiltSlot = 1, kZoomSlot = 2;

std::string hex(std::span<const std::uint8_t> bytes) {
  std::string out;
  char b[4];
  for (std::uint8_t v : bytes) {
    std::snprintf(b, sizeof b, " %02X", v);
    out += b;
  }
  return out.empty() ? out : out.substr(1);
}

}  // namespace

ViscaBackend::ViscaBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                           std::vector<JointCapabilities> limits, int baud, std::chrono::milliseconds reply_timeout)
    // Positions are signed 16-bit on the wire; the camera's own range is the camera's to enforce.
    : SerialServoBackend(std::move(transport), std::move(joints), std::move(limits), -32768, 32767),
      reply_timeout_(reply_timeout) {
  using namespace visca;
  if (baud <= 0) throw std::invalid_argument("a VISCA line needs a baud rate");
  if (reply_timeout_.count() <= 0) {
    const double wire = 10.0 * 18.0 / baud;
    reply_timeout_ = std::chrono::milliseconds(50 + 34 + static_cast<long>(std::ceil(2000.0 * wire)));
  }
  for (size_t i = 0; i < joints_.size(); ++i) {
    Joint& j = joints_[i];
    const JointCalibration& cal = j.cal;
    const std::string name = "joint " + cal.joint;
    if (cal.channel < 1 || cal.channel > kMaxCameras) throw std::invalid_argument(name + ": VISCA cameras are 1..7");
    if (!cal.table.empty()) throw std::invalid_argument(name + ": a VISCA calibration is linear (no table)");
    size_t slot = kPanSlot;
    if (cal.axis == Axis::tilt)
      slot = kTiltSlot;
    else if (cal.axis == Axis::zoom)
      slot = kZoomSlot;
    else if (cal.axis != Axis::pan)
      throw std::invalid_argument(name + ": a VISCA camera's axes are pan, tilt and zoom, not " + axis_name(cal.axis));
    auto c = std::find_if(cameras_.begin(), cameras_.end(), [&](const Camera& k) { return k.address == cal.channel; });
    if (c == cameras_.end()) {
      Camera fresh;
      fresh.address = cal.channel;
      c = cameras_.insert(cameras_.end(), fresh);
    }
    if (c->joint[slot] >= 0)
      throw std::invalid_argument("joints " + joints_[static_cast<size_t>(c->joint[slot])].cal.joint + " and " +
                                  cal.joint + " are both the " + axis_name(cal.axis) + " of camera " +
                                  std::to_string(cal.channel));
    c->joint[slot] = static_cast<int>(i);
    j.caps.position_mode = true;
    j.caps.velocity_mode = false;
    if (slot == kZoomSlot) {
      j.caps.speed_mode = false;
      j.caps.resolution = 1.0 / kZoomTele;
    } else {
      // The camera's top speed, in joint units: its fastest code.
      const double top_deg_s = slot == kPanSlot ? pan_speed(kPanSpeeds) : tilt_speed(kTiltSpeeds);
      const double top = std::abs(cal.to_joint_rate(top_deg_s * kCountsPerDegree));
      j.caps.speed_mode = true;
      j.caps.max_velocity = j.caps.max_velocity > 0 ? std::min(j.caps.max_velocity, top) : top;
    }
  }
  read_position_.assign(joints_.size(), 0.0);
  read_at_.assign(joints_.size(), {});
  // Address Set comes back round the chain with the address the last camera would give the next one.
  cameras_on_line_ = exchange(address_set(), 0, Reply::Kind::address_set, "Address Set").next_address - 1;
  for (const Camera& c : cameras_)
    if (c.address > cameras_on_line_)
      throw TransportError(transport_->describe() + ": Address Set found " + std::to_string(cameras_on_line_) +
                           " camera(s) on the line; the rig maps " + who(c.address));
  for (Camera& c : cameras_) {
    const Reply r = exchange(if_clear(c.address), c.address, Reply::Kind::completion, "IF_Clear");
    if (r.kind == Reply::Kind::error) fail(c.address, "IF_Clear", r);
  }
  read();  // where each camera stands: the axes no joint maps stay there
}

ViscaBackend::~ViscaBackend() {
  // The last targets asked for are not dropped for want of a socket.
  try {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    auto waiting_any = [&] {
      return std::any_of(cameras_.begin(), cameras_.end(), [&](const Camera& c) { return waiting(c.address); });
    };
    while (waiting_any() && std::chrono::steady_clock::now() < deadline) {
      flush();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  } catch (const std::exception&) {
  }
}

ViscaBackend::Camera& ViscaBackend::camera(int address) {
  for (auto& c : cameras_)
    if (c.address == address) return c;
  throw std::invalid_argument("the rig maps no joint to VISCA camera " + std::to_string(address));
}
const ViscaBackend::Camera& ViscaBackend::camera(int address) const {
  return const_cast<ViscaBackend*>(this)->camera(address);
}

std::string ViscaBackend::who(int address) const {
  std::string names;
  for (const auto& c : cameras_)
    if (c.address == address)
      for (int j : c.joint)
        if (j >= 0) names += (names.empty() ? "" : ", ") + joints_[static_cast<size_t>(j)].cal.joint;
  return "camera " + std::to_string(address) + (names.empty() ? "" : " (" + names + ")");
}

int ViscaBackend::busy_sockets(int address) const {
  const Camera& c = camera(address);
  return static_cast<int>(std::count_if(c.socket.begin() + 1, c.socket.end(), [](int s) { return s != 0; }));
}

bool ViscaBackend::waiting(int address) const {
  const Camera& c = camera(address);
  return (c.want && c.want != c.sent) || (c.want_zoom && c.want_zoom != c.sent_zoom);
}

void ViscaBackend::fail(int address, const std::string& what, const Reply& r) {
  ++error_replies_;
  const visca::Bytes bytes{static_cast<std::uint8_t>((address + 8) << 4), static_cast<std::uint8_t>(0x60 | r.socket),
                           r.error, visca::kTerminator};
  throw TransportError(transport_->describe() + ": " + who(address) + ": " + what + ": " + visca::error_name(r.error) +
                       " (" + hex(bytes) + ")");
}

void ViscaBackend::dispatch(const Reply& r, const visca::Bytes& sent) {
  switch (r.kind) {
    case Reply::Kind::completion:
      for (auto& c : cameras_)
        if (c.address == r.camera && r.socket >= 1) {
          // A socket that holds nothing cannot complete: a reply doubled on the line (or a garbled one).
          if (!c.socket[static_cast<size_t>(r.socket)]) count("unexpected_replies");
          c.socket[static_cast<size_t>(r.socket)] = 0;
        }
      return;
    case Reply::Kind::ack:
      // A late ACK (its exchange timed out): the socket is busy until its Completion, whatever it holds. An ACK
      // for a socket already busy was doubled on the line.
      for (auto& c : cameras_)
        if (c.address == r.camera) {
          if (c.socket[static_cast<size_t>(r.socket)]) count("unexpected_replies");
          if (!c.socket[static_cast<size_t>(r.socket)]) c.socket[static_cast<size_t>(r.socket)] = kPanTiltUse;
        }
      return;
    case Reply::Kind::error:  // never taken for anything but an error, even when nothing waits for it
      fail(r.camera, "an error reply to no command waiting for one", r);
    case Reply::Kind::returned:
      if (r.data == sent)
        throw TransportError(transport_->describe() + ": " + hex(sent) +
                             " came back round the chain: no camera took it (no camera " +
                             std::to_string(sent[0] & 0x0F) + " on the line)");
      return;
    case Reply::Kind::answer:
    case Reply::Kind::address_set:
      return;  // late answers to exchanges that timed out
  }
}

Reply ViscaBackend::exchange(const visca::Bytes& packet, int address, Reply::Kind want, const std::string& what) {
  // What has come in meanwhile is not this packet's answer (a Completion, or a reply doubled on the line).
  for (const auto& r : decoder_.feed(transport_->read(64, std::chrono::milliseconds(0)))) dispatch(r, {});
  transport_->write(packet);
  ++packets_sent_;
  bytes_sent_ += static_cast<long>(packet.size());
  const auto deadline = std::chrono::steady_clock::now() + reply_timeout_;
  for (;;) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      count("reply_timeouts");
      throw LineGlitch(transport_->describe() + ": " + (address ? who(address) + ": " : "") + what +
                       ": no answer within " + std::to_string(reply_timeout_.count()) + " ms");
    }
    // No more than the shortest reply (3 bytes) at a time: a short one is never waited past.
    const size_t need = decoder_.pending() < 3 ? 3 - decoder_.pending() : 1;
    std::optional<Reply> got;
    for (auto& r : decoder_.feed(transport_->read(need, left))) {
      const bool ours = r.camera == address && (r.kind == Reply::Kind::error ||
                                                (r.kind == want && (want != Reply::Kind::completion || r.socket == 0)));
      if (!got && ours)
        got = std::move(r);
      else
        dispatch(r, packet);
    }
    if (got) return *got;
  }
}

void ViscaBackend::command(Camera& c, const visca::Bytes& packet, int use, const std::string& what) {
  bool afresh = false;
  for (int attempt = 0;; ++attempt) {
    try {
      if (afresh) resync(c);
      const Reply r = exchange(packet, c.address, Reply::Kind::ack, what);
      if (r.kind == Reply::Kind::error) {
        // Garbled on its way (a syntax error), or no socket free where the count said one was: the line, not the
        // command, is at fault.
        const bool line = r.error == visca::kSyntaxError || r.error == visca::kBufferFull;
        if (!line || attempt >= retries_) fail(c.address, what, r);
        ++error_replies_;
        count("retries");
        afresh = true;
        continue;
      }
      c.socket[static_cast<size_t>(r.socket)] = use;
      ++commands_sent_;
      return;
    } catch (const LineGlitch& e) {
      if (attempt >= retries_)
        throw TransportError(std::string(e.what()) + " (" + std::to_string(attempt + 1) + " tries)");
      count("retries");
      afresh = true;
    }
  }
}

void ViscaBackend::resync(Camera& c) {
  count("resyncs");
  decoder_.clear();
  drain();
  const Reply r =
      exchange(visca::if_clear(c.address), c.address, Reply::Kind::completion, "IF_Clear (resynchronising)");
  if (r.kind == Reply::Kind::error) fail(c.address, "IF_Clear (resynchronising)", r);
  c.socket.fill(0);
  c.sent.reset();
  c.sent_zoom.reset();
}

std::map<std::string, long> ViscaBackend::line_errors() const {
  auto e = line_errors_;
  if (decoder_.malformed()) e["malformed_replies"] += decoder_.malformed();
  if (decoder_.discarded()) e["stray_bytes"] += decoder_.discarded();
  if (error_replies_) e["error_replies"] = error_replies_;
  return e;
}

void ViscaBackend::poll() {
  const bool busy = std::any_of(cameras_.begin(), cameras_.end(), [](const Camera& c) {
    return std::any_of(c.socket.begin() + 1, c.socket.end(), [](int s) { return s != 0; });
  });
  if (!busy) return;  // nothing can come
  for (const auto& r : decoder_.feed(transport_->read(64, std::chrono::milliseconds(1)))) dispatch(r, {});
}

void ViscaBackend::flush() {
  poll();
  auto free_socket = [](const Camera& c) { return std::count(c.socket.begin() + 1, c.socket.end(), 0) > 0; };
  for (Camera& c : cameras_) {
    if (!waiting(c.address) || free_socket(c)) {
      c.blocked_since.reset();
    } else if (!c.blocked_since) {
      c.blocked_since = std::chrono::steady_clock::now();
    } else if (std::chrono::steady_clock::now() - *c.blocked_since > kStuck) {
      count("stuck_sockets");
      c.blocked_since.reset();
      resync(c);
    }
    if (c.want && c.want != c.sent && free_socket(c)) {
      const PanTilt w = *c.want;
      command(c, visca::pan_tilt_absolute(c.address, w.pan_speed, w.tilt_speed, w.pan, w.tilt), kPanTiltUse,
              "Pan-tilt Absolute to pan " + std::to_string(w.pan) + ", tilt " + std::to_string(w.tilt) + " counts");
      c.sent = w;
    }
    if (c.want_zoom && c.want_zoom != c.sent_zoom && free_socket(c)) {
      command(c, visca::zoom_direct(c.address, *c.want_zoom), kZoomUse,
              "Zoom Direct to " + std::to_string(*c.want_zoom));
      c.sent_zoom = c.want_zoom;
    }
  }
}

void ViscaBackend::write(const std::vector<JointCommand>& commands) {
  for (const auto& cmd : commands) {
    if (cmd.mode == CommandMode::velocity)
      throw std::invalid_argument(
          "the VISCA backend moves its cameras to positions (position or position_speed), "
          "not at rates: joint " +
          cmd.joint);
    Joint& j = joint(cmd.joint);
    Camera& c = camera(j.cal.channel);
    const double q = std::clamp(cmd.value, j.caps.min_position, j.caps.max_position);
    if (j.cal.axis == Axis::zoom) {
      c.want_zoom = static_cast<std::uint16_t>(step_within(q * visca::kZoomTele,
                                                           std::max(0.0, j.caps.min_position * visca::kZoomTele),
                                                           std::min(65535.0, j.caps.max_position * visca::kZoomTele)));
      j.commanded = *c.want_zoom / static_cast<double>(visca::kZoomTele);
    } else {
      // A speed of 0 (or none) is as fast as the joint may go, as for a plain position.
      const double speed = cmd.mode == CommandMode::position_speed && std::abs(cmd.speed) > 0
                               ? std::min(std::abs(cmd.speed), j.caps.max_velocity)
                               : j.caps.max_velocity;
      const double deg_s = std::abs(j.cal.to_device_rate(speed)) / visca::kCountsPerDegree;  // the camera's degrees
      const double a = j.cal.to_device(j.caps.min_position), b = j.cal.to_device(j.caps.max_position);
      const auto counts = static_cast<std::int16_t>(
          step_within(j.cal.to_device(q), std::max(std::min(a, b), -32768.0), std::min(std::max(a, b), 32767.0)));
      PanTilt w = c.want.value_or(c.found);
      if (j.cal.axis == Axis::pan) {
        w.pan = counts;
        w.pan_speed = visca::pan_speed_code(deg_s);
      } else {
        w.tilt = counts;
        w.tilt_speed = visca::tilt_speed_code(deg_s);
      }
      c.want = w;
      j.commanded = j.cal.to_joint(counts);
    }
    j.sent = true;
  }
  flush();
}

std::vector<JointState> ViscaBackend::read() {
  std::vector<double> q(joints_.size(), 0.0);
  auto answer = [&](Camera& c, const visca::Bytes& inquiry, size_t nibbles, const char* what) {
    const Reply r = exchange(inquiry, c.address, Reply::Kind::answer, what);
    if (r.kind == Reply::Kind::error) fail(c.address, what, r);
    if (r.data.size() != nibbles || std::any_of(r.data.begin(), r.data.end(), [](std::uint8_t b) { return b > 0x0F; }))
      throw TransportError(transport_->describe() + ": " + who(c.address) + ": " + what + ": an answer of " +
                           std::to_string(r.data.size()) + " bytes (" + hex(r.data) + ") instead of " +
                           std::to_string(nibbles) + " nibbles");
    return r;
  };
  for (Camera& c : cameras_) {
    if (c.joint[kPanSlot] >= 0 || c.joint[kTiltSlot] >= 0) {
      const Reply r = answer(c, visca::pan_tilt_inquiry(c.address), 8, "Pan-tilt Position Inquiry");
      c.found.pan = r.int16_at(0);
      c.found.tilt = r.int16_at(4);
      for (size_t slot : {kPanSlot, kTiltSlot})
        if (const int i = c.joint[slot]; i >= 0)
          q[static_cast<size_t>(i)] =
              joints_[static_cast<size_t>(i)].cal.to_joint(slot == kPanSlot ? c.found.pan : c.found.tilt);
    }
    if (const int i = c.joint[kZoomSlot]; i >= 0)
      q[static_cast<size_t>(i)] = answer(c, visca::zoom_inquiry(c.address), 4, "Zoom Position Inquiry").uint16_at(0) /
                                  static_cast<double>(visca::kZoomTele);
  }
  const auto now = std::chrono::steady_clock::now();
  std::vector<JointState> out;
  for (size_t i = 0; i < joints_.size(); ++i) {
    const double dt = std::chrono::duration<double>(now - read_at_[i]).count();
    const bool before = read_at_[i] != std::chrono::steady_clock::time_point{};
    out.push_back({joints_[i].cal.joint, q[i], before && dt > 0 ? (q[i] - read_position_[i]) / dt : 0.0});
    read_position_[i] = q[i];
    read_at_[i] = now;
  }
  return out;
}

void ViscaBackend::stop() {
  for (Camera& c : cameras_) {
    for (int y = 1; y <= visca::kSockets; ++y) {
      if (!c.socket[static_cast<size_t>(y)]) continue;
      const std::string what = "Cancel of socket " + std::to_string(y);
      const Reply r = exchange(visca::cancel(c.address, y), c.address, Reply::Kind::error, what);
      // Cancelled; or no socket: its command had been executed (its Completion came first).
      if (r.socket != y || (r.error != visca::kCancelled && r.error != visca::kNoSocket)) fail(c.address, what, r);
      c.socket[static_cast<size_t>(y)] = 0;
    }
    if (c.joint[kPanSlot] >= 0 || c.joint[kTiltSlot] >= 0) {
      const PanTilt speeds = c.sent.value_or(c.found);
      command(c, visca::pan_tilt_stop(c.address, speeds.pan_speed, speeds.tilt_speed), kPanTiltUse, "Pan-tilt Stop");
    }
    c.want.reset();
    c.sent.reset();
    c.want_zoom.reset();
    c.sent_zoom.reset();
  }
  for (const auto& s : read()) joint(s.joint).commanded = s.position;
}

EmulatorThread::EmulatorThread(Kind kind, std::unique_ptr<PtyTransport> device, int maestro_device)
    : kind_(kind), device_(std::move(device)), maestro_(24, maestro_device) {
  if (kind == Kind::dynamixel) throw std::invalid_argument("a Dynamixel emulator is built with its bus");
  if (kind == Kind::visca) throw std::invalid_argument("a VISCA emulator is built with its chain");
  thread_ = std::thread(&EmulatorThread::loop, this);
}

EmulatorThread::EmulatorThread(std::unique_ptr<PtyTransport> device, dynamixel::Bus bus)
    : kind_(Kind::dynamixel), device_(std::move(device)), dynamixel_(std::move(bus)) {
  thread_ = std::thread(&EmulatorThread::loop, this);
}

EmulatorThread::EmulatorThread(std::unique_ptr<PtyTransport> device, visca::Chain chain, int baud)
    : kind_(Kind::visca), device_(std::move(device)), visca_(std::move(chain)), baud_(baud) {
  if (baud < 0) throw std::invalid_argument("a negative baud rate");
  thread_ = std::thread(&EmulatorThread::loop, this);
}

EmulatorThread::~EmulatorThread() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void EmulatorThread::loop() {
  if (kind_ == Kind::visca) return visca_loop();
  auto last = std::chrono::steady_clock::now();
  double last_clock = -1.0;  // the followed clock's last reading (none yet)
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
      double dt = std::chrono::duration<double>(now - last).count();
      if (const std::atomic<double>* clock = clock_.load()) {
        const double t = clock->load();
        dt = last_clock < 0 ? 0.0 : std::max(0.0, t - last_clock);
        last_clock = t;
      }
      maestro_.advance(dt);
      dynamixel_.advance(dt);
      last = now;
      bytes_taken_ += static_cast<long>(bytes.size());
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

// VISCA on the line's time (the pty itself is instant, as the other emulators take it): at baud, each byte takes 10
// bits. A byte the host writes reaches the camera one byte time after the byte before it, or after it is read when
// the line was idle; a packet is taken in when its FF has arrived (the cameras answer nothing sooner), and each
// reply packet is written to the pty when its last byte would have reached the host, its bytes one byte time each
// after the return line is free (the line is full duplex: replies and commands do not wait for each other). The
// chain moves on the steady clock. Events fall within a millisecond of their time (poll's resolution); the D70's
// habit of taking commands once a video field is not modelled.
void EmulatorThread::visca_loop() {
  using Clock = std::chrono::steady_clock;
  const auto byte_time =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(baud_ > 0 ? 10.0 / baud_ : 0.0));
  std::deque<std::pair<Clock::time_point, std::uint8_t>> incoming;  // each byte, when the camera has it
  std::deque<std::pair<Clock::time_point, visca::Bytes>> outgoing;  // each reply, when the host has it
  auto last = Clock::now(), rx_free = last, tx_free = last;
  while (!stop_) {
    auto now = Clock::now();
    auto next = now + std::chrono::milliseconds(2);
    if (!incoming.empty()) next = std::min(next, incoming.front().first);
    if (!outgoing.empty()) next = std::min(next, outgoing.front().first);
    std::vector<std::uint8_t> bytes;
    try {
      const auto wait = std::chrono::ceil<std::chrono::milliseconds>(std::max(next - now, Clock::duration::zero()));
      bytes = device_->read(1, wait);
      if (!bytes.empty()) {
        const auto more = device_->read(255, std::chrono::milliseconds(0));
        bytes.insert(bytes.end(), more.begin(), more.end());
      }
    } catch (const TransportError&) {
      return;  // the host end closed: the cameras are unplugged
    }
    now = Clock::now();
    for (std::uint8_t b : bytes) {
      rx_free = std::max(now, rx_free) + byte_time;
      incoming.emplace_back(rx_free, b);
    }
    visca::Bytes arrived, replies;
    while (!incoming.empty() && incoming.front().first <= now) {
      arrived.push_back(incoming.front().second);
      incoming.pop_front();
    }
    {
      std::lock_guard lock(mutex_);
      replies = visca_.advance(std::chrono::duration<double>(now - last).count());
      last = now;
      const auto r = visca_.feed(arrived);
      bytes_taken_ += static_cast<long>(arrived.size());
      replies.insert(replies.end(), r.begin(), r.end());
    }
    for (auto it = replies.begin(); it != replies.end();) {  // one packet at a time on the line back
      const auto end = std::find(it, replies.end(), visca::kTerminator) + 1;
      tx_free = std::max(now, tx_free) + byte_time * (end - it);
      outgoing.emplace_back(tx_free, visca::Bytes(it, end));
      it = end;
    }
    try {
      while (!outgoing.empty() && outgoing.front().first <= Clock::now()) {
        device_->write(outgoing.front().second);
        outgoing.pop_front();
      }
    } catch (const TransportError&) {
      return;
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
long EmulatorThread::bytes_taken() const {
  std::lock_guard lock(mutex_);
  return bytes_taken_;
}

std::map<std::string, long> EmulatorThread::line_errors() const {
  std::lock_guard lock(mutex_);
  std::map<std::string, long> e;
  auto put = [&](const char* what, long n) {
    if (n) e[what] = n;
  };
  switch (kind_) {
    case Kind::mini_ssc:
      put("broken_packets", mini_ssc_.broken());
      put("stray_bytes", mini_ssc_.stray());
      break;
    case Kind::maestro:
      put("protocol_errors", maestro_.protocol_errors());
      break;
    case Kind::dynamixel:
      put("crc_errors", dynamixel_.crc_errors());
      put("stray_bytes", dynamixel_.discarded());
      break;
    case Kind::visca:
      put("syntax_errors", visca_.errors_sent(visca::kSyntaxError));
      put("buffer_full_errors", visca_.errors_sent(visca::kBufferFull));
      break;
  }
  return e;
}

long EmulatorThread::packets() const {
  std::lock_guard lock(mutex_);
  switch (kind_) {
    case Kind::dynamixel:
      return dynamixel_.sync_writes();
    case Kind::visca:
      return visca_.packets();
    default:
      return mini_ssc_.packets();
  }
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
    case Kind::visca: {
      using namespace visca;
      std::lock_guard lock(mutex_);
      if (c.channel < 1 || c.channel > visca_.cameras()) return std::nullopt;
      if (c.axis == Axis::zoom) {
        if (auto z = visca_.zoom_target(c.channel))
          return JointCommand{c.joint, CommandMode::position, *z / static_cast<double>(kZoomTele)};
        return std::nullopt;
      }
      const auto t = visca_.pan_tilt_target(c.channel);
      if (!t || (c.axis != Axis::pan && c.axis != Axis::tilt)) return std::nullopt;
      const bool pan = c.axis == Axis::pan;
      const double counts_per_s = (pan ? pan_speed(t->pan_speed) : tilt_speed(t->tilt_speed)) * kCountsPerDegree;
      return JointCommand{c.joint, CommandMode::position_speed, c.to_joint(pan ? t->pan : t->tilt),
                          std::abs(c.to_joint_rate(counts_per_s))};
    }
  }
  return std::nullopt;
}

void EmulatorThread::report_state(const JointCalibration& c, double position, double velocity) {
  if (kind_ == Kind::visca) {
    // A VISCA camera reports positions only.
    const bool axis = c.axis == Axis::pan || c.axis == Axis::tilt || c.axis == Axis::zoom;
    std::lock_guard lock(mutex_);
    if (axis && c.channel >= 1 && c.channel <= visca_.cameras())
      visca_.set_present(c.channel, c.axis, c.axis == Axis::zoom ? position * visca::kZoomTele : c.to_device(position));
    return;
  }
  if (kind_ != Kind::dynamixel) return;
  const double ticks = std::round(c.to_device(position));
  const double units = std::round(c.to_device_rate(velocity) / dynamixel::kTicksPerSecondPerUnit);
  auto to_int32 = [](double v) { return static_cast<std::int32_t>(std::clamp(v, -2147483648.0, 2147483647.0)); };
  std::lock_guard lock(mutex_);
  if (dynamixel_.has(c.channel)) dynamixel_.set_present(c.channel, to_int32(ticks), to_int32(units));
}

void SerialServoBackend::probe(std::ostream& out) {
  for (const auto& st : read()) out << "  " << st.joint << ": " << rad2deg(st.position) << " deg\n";
}

void MiniSscBackend::probe(std::ostream& out) {
  out << "the Mini SSC II is one-way: nothing can answer, nothing was sent\n";
}

void MaestroBackend::probe(std::ostream& out) {
  const std::uint16_t bits = errors();
  out << "errors: 0x" << std::hex << bits << std::dec << (bits ? " (see the Maestro's error bits)" : " (none)") << "\n";
  SerialServoBackend::probe(out);
}

void DynamixelBackend::probe(std::ostream& out) {
  out << "every servo answered (velocity mode, torque on, goal velocity 0)\n";
  for (const auto& st : read())
    out << "  " << st.joint << ": " << rad2deg(st.position) << " deg, " << rad2deg(st.velocity)
        << " deg/s (velocity limit " << velocity_limit(st.joint) << " x 0.229 rpm)\n";
}

void ViscaBackend::probe(std::ostream& out) {
  out << "Address Set found " << cameras_on_line() << " camera(s) on the chain; positions read back:\n";
  for (const auto& st : read()) {
    const bool zoom = joint(st.joint).cal.axis == Axis::zoom;
    out << "  " << st.joint << ": " << (zoom ? st.position : rad2deg(st.position) + 0.0)
        << (zoom ? " (zoom: 0 wide, 1 tele)" : " deg") << "\n";
  }
}

}  // namespace gazelab
