#include "gazelab/hw/dynamixel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gazelab::dynamixel {
namespace {

constexpr std::uint8_t kHeader[4] = {0xFF, 0xFF, 0xFD, 0x00};

std::uint8_t id_byte(int id) {
  if (id < 0 || (id > kMaxId && id != kBroadcast)) throw std::invalid_argument("Dynamixel IDs are 0..252 or FE");
  return static_cast<std::uint8_t>(id);
}

// Where a header starts in bytes, or bytes.size(); a header cut off at the end counts as found where it starts.
std::size_t find_header(const Bytes& b) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    std::size_t k = 0;
    while (k < 4 && i + k < b.size() && b[i + k] == kHeader[k]) ++k;
    if (k == 4 || i + k == b.size()) return i;
  }
  return b.size();
}

}  // namespace

const char* error_name(std::uint8_t error) {
  switch (error & 0x7F) {
    case 0:
      return "no error";
    case kResultFail:
      return "result fail";
    case kInstructionError:
      return "instruction error";
    case kCrcError:
      return "CRC error";
    case kDataRangeError:
      return "data range error";
    case kDataLengthError:
      return "data length error";
    case kDataLimitError:
      return "data limit error";
    case kAccessError:
      return "access error";
    default:
      return "unknown error";
  }
}

std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0;
  for (std::uint8_t b : bytes) {
    crc ^= static_cast<std::uint16_t>(b << 8);
    for (int bit = 0; bit < 8; ++bit) crc = static_cast<std::uint16_t>(crc & 0x8000 ? (crc << 1) ^ 0x8005 : crc << 1);
  }
  return crc;
}

Bytes stuff(std::span<const std::uint8_t> bytes) {
  Bytes out;
  out.reserve(bytes.size() + bytes.size() / 3);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    out.push_back(bytes[i]);
    if (i >= 2 && bytes[i - 2] == 0xFF && bytes[i - 1] == 0xFF && bytes[i] == 0xFD) out.push_back(0xFD);
  }
  return out;
}

Bytes unstuff(std::span<const std::uint8_t> bytes) {
  Bytes out;
  out.reserve(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    out.push_back(bytes[i]);
    if (i >= 2 && bytes[i - 2] == 0xFF && bytes[i - 1] == 0xFF && bytes[i] == 0xFD && i + 1 < bytes.size() &&
        bytes[i + 1] == 0xFD)
      ++i;  // the stuffed FD
  }
  return out;
}

std::array<std::uint8_t, 2> le16(std::uint16_t v) {
  return {static_cast<std::uint8_t>(v & 0xFF), static_cast<std::uint8_t>(v >> 8)};
}

std::array<std::uint8_t, 4> le32(std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  return {static_cast<std::uint8_t>(u & 0xFF), static_cast<std::uint8_t>((u >> 8) & 0xFF),
          static_cast<std::uint8_t>((u >> 16) & 0xFF), static_cast<std::uint8_t>(u >> 24)};
}

std::int32_t int32_at(std::span<const std::uint8_t> b, std::size_t offset) {
  if (offset + 4 > b.size()) throw std::out_of_range("a 4-byte value past the end of the data");
  const std::uint32_t u = static_cast<std::uint32_t>(b[offset]) | (static_cast<std::uint32_t>(b[offset + 1]) << 8) |
                          (static_cast<std::uint32_t>(b[offset + 2]) << 16) |
                          (static_cast<std::uint32_t>(b[offset + 3]) << 24);
  return static_cast<std::int32_t>(u);
}

Bytes packet(std::uint8_t id, std::uint8_t instruction, std::span<const std::uint8_t> params) {
  Bytes body{instruction};
  body.insert(body.end(), params.begin(), params.end());
  const Bytes stuffed = stuff(body);
  const std::size_t length = stuffed.size() + 2;
  if (length > 0xFFFF) throw std::invalid_argument("a Dynamixel packet of more than 65535 bytes");
  Bytes out(kHeader, kHeader + 4);
  out.push_back(id);
  const auto len = le16(static_cast<std::uint16_t>(length));
  out.insert(out.end(), len.begin(), len.end());
  out.insert(out.end(), stuffed.begin(), stuffed.end());
  const auto crc = le16(crc16(out));
  out.insert(out.end(), crc.begin(), crc.end());
  return out;
}

Bytes status_packet(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> data) {
  Bytes params{error};
  params.insert(params.end(), data.begin(), data.end());
  return packet(id, kStatus, params);
}

Bytes ping(std::uint8_t id) { return packet(id_byte(id), kPing, {}); }

Bytes write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data) {
  const auto a = le16(address);
  Bytes params(a.begin(), a.end());
  params.insert(params.end(), data.begin(), data.end());
  return packet(id_byte(id), kWrite, params);
}

Bytes read(std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  const auto a = le16(address), n = le16(length);
  const Bytes params{a[0], a[1], n[0], n[1]};
  return packet(id_byte(id), kRead, params);
}

Bytes sync_write(std::uint16_t address, std::uint16_t length,
                 const std::vector<std::pair<std::uint8_t, Bytes>>& entries) {
  const auto a = le16(address), n = le16(length);
  Bytes params{a[0], a[1], n[0], n[1]};
  for (const auto& [id, data] : entries) {
    if (data.size() != length) throw std::invalid_argument("a Sync Write entry of the wrong length");
    params.push_back(id_byte(id));
    params.insert(params.end(), data.begin(), data.end());
  }
  return packet(kBroadcast, kSyncWrite, params);
}

Bytes sync_read(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids) {
  const auto a = le16(address), n = le16(length);
  Bytes params{a[0], a[1], n[0], n[1]};
  for (std::uint8_t id : ids) params.push_back(id_byte(id));
  return packet(kBroadcast, kSyncRead, params);
}

std::vector<Packet> Decoder::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  std::vector<Packet> out;
  auto drop = [&](std::size_t n) { buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(n)); };
  for (;;) {
    const std::size_t start = find_header(buffer_);
    discarded_ += static_cast<long>(start);
    drop(start);
    if (buffer_.size() < 7) return out;  // header, ID, LEN
    const std::size_t length = buffer_[5] | (buffer_[6] << 8);
    if (length < 3 || length > kMaxLength) {  // not even INST and CRC, or absurd: not a header after all
      ++discarded_;
      drop(1);
      continue;
    }
    const std::size_t total = 7 + length;
    if (buffer_.size() < total) return out;
    const std::uint16_t crc = crc16(std::span(buffer_).first(total - 2));
    if ((buffer_[total - 2] | (buffer_[total - 1] << 8)) != crc) {
      ++crc_errors_;
      crc_failed_.push_back(buffer_[4]);
      ++discarded_;
      drop(1);
      continue;
    }
    const Bytes body = unstuff(std::span(buffer_).subspan(7, length - 2));
    out.push_back({buffer_[4], body[0], Bytes(body.begin() + 1, body.end())});
    drop(total);
  }
}

std::vector<std::uint8_t> Decoder::take_crc_failures() {
  std::vector<std::uint8_t> ids;
  ids.swap(crc_failed_);
  return ids;
}

Bus::Bus(std::vector<int> ids, std::uint16_t model_number, std::int32_t velocity_limit) {
  for (int id : ids) {
    id_byte(id);
    if (id == kBroadcast) throw std::invalid_argument("FE is the broadcast ID, no servo's");
    Servo& s = servos_[id];
    const auto m = le16(model_number);
    std::copy(m.begin(), m.end(), s.table.begin() + kModelNumber);
    s.table[kFirmwareVersion] = 45;
    s.table[kId] = static_cast<std::uint8_t>(id);
    s.table[kBaudRate] = 1;  // 57600
    s.table[kOperatingMode] = kPositionMode;
    const auto v = le32(velocity_limit);
    std::copy(v.begin(), v.end(), s.table.begin() + kVelocityLimit);
    s.table[68] = 2;  // Status Return Level: answer everything
    // Present Position at power-on: the middle of the turn.
    s.position = kTicksPerRev / 2;
    const auto p = le32(static_cast<std::int32_t>(s.position));
    std::copy(p.begin(), p.end(), s.table.begin() + kPresentPosition);
  }
}

std::vector<int> Bus::ids() const {
  std::vector<int> out;
  for (const auto& [id, s] : servos_) out.push_back(id);
  return out;
}

Bus::Servo& Bus::servo(int id) {
  auto it = servos_.find(id);
  if (it == servos_.end()) throw std::out_of_range("no servo with ID " + std::to_string(id) + " on the bus");
  return it->second;
}
const Bus::Servo& Bus::servo(int id) const { return const_cast<Bus*>(this)->servo(id); }

bool Bus::torque(int id) const { return servo(id).table[kTorqueEnable] != 0; }
std::uint8_t Bus::operating_mode(int id) const { return servo(id).table[kOperatingMode]; }
std::int32_t Bus::goal_velocity(int id) const { return int32_at(servo(id).table, kGoalVelocity); }
std::int32_t Bus::present_velocity(int id) const { return int32_at(servo(id).table, kPresentVelocity); }
std::int32_t Bus::present_position(int id) const { return int32_at(servo(id).table, kPresentPosition); }

void Bus::set_present(int id, std::int32_t position, std::int32_t velocity) {
  Servo& s = servo(id);
  s.external = true;
  s.position = position;
  const auto p = le32(position), v = le32(velocity);
  std::copy(p.begin(), p.end(), s.table.begin() + kPresentPosition);
  std::copy(v.begin(), v.end(), s.table.begin() + kPresentVelocity);
}

void Bus::set_hardware_error(int id, std::uint8_t bits) { servo(id).table[kHardwareErrorStatus] = bits; }

void Bus::advance(double seconds) {
  for (auto& [id, s] : servos_) {
    s.silent += seconds;
    const std::uint8_t watchdog = s.table[kBusWatchdog];
    if (watchdog >= 1 && watchdog <= 127 && s.silent > watchdog * 0.020) {
      s.table[kBusWatchdog] = 0xFF;  // the error: it stops, and takes no new goal until cleared
      const auto zero = le32(0);
      std::copy(zero.begin(), zero.end(), s.table.begin() + kGoalVelocity);
    }
    if (s.external) continue;
    const bool moving = s.table[kTorqueEnable] && s.table[kOperatingMode] == kVelocityMode;
    const std::int32_t v = moving ? int32_at(s.table, kGoalVelocity) : 0;
    s.position += v * kTicksPerSecondPerUnit * seconds;
    const auto p = le32(static_cast<std::int32_t>(std::floor(s.position))), pv = le32(v);
    std::copy(p.begin(), p.end(), s.table.begin() + kPresentPosition);
    std::copy(pv.begin(), pv.end(), s.table.begin() + kPresentVelocity);
  }
}

std::uint8_t Bus::write_table(Servo& s, std::uint16_t address, std::span<const std::uint8_t> data) {
  const std::size_t end = address + data.size();
  if (data.empty() || end > s.table.size()) return kAccessError;
  auto covers = [&](std::uint16_t a, std::size_t size) { return address <= a && a + size <= end; };
  auto overlaps = [&](std::size_t a, std::size_t b) { return address < b && a < end; };  // [a, b)
  // Read-only: model, firmware; Registered Instruction, Hardware Error Status; Realtime Tick .. Present Temperature.
  if (overlaps(0, 7) || overlaps(69, 71) || overlaps(120, 147)) return kAccessError;
  if (overlaps(0, 64) && s.table[kTorqueEnable]) return kAccessError;  // EEPROM with the torque on
  auto value = [&](std::uint16_t a) { return data[a - address]; };
  if (covers(kOperatingMode, 1)) {
    const std::uint8_t m = value(kOperatingMode);
    if (m != 0 && m != kVelocityMode && m != kPositionMode && m != kExtendedPositionMode && m != 5 && m != 16)
      return kDataRangeError;
  }
  if (covers(kTorqueEnable, 1) && value(kTorqueEnable) > 1) return kDataRangeError;
  if (covers(kBusWatchdog, 1) && value(kBusWatchdog) > 127) return kDataRangeError;
  if (overlaps(kGoalVelocity, kGoalVelocity + 4) && s.table[kBusWatchdog] == 0xFF && !covers(kBusWatchdog, 1))
    return kAccessError;  // read-only while the watchdog's error stands
  if (covers(kGoalVelocity, 4)) {
    const std::int32_t limit =
        covers(kVelocityLimit, 4) ? int32_at(data, kVelocityLimit - address) : int32_at(s.table, kVelocityLimit);
    if (std::abs(int32_at(data, kGoalVelocity - address)) > limit) return kDataLimitError;
  }
  std::copy(data.begin(), data.end(), s.table.begin() + address);
  return 0;
}

Bytes Bus::status(int id, std::uint8_t error, std::span<const std::uint8_t> data) const {
  if (servo(id).table[kHardwareErrorStatus]) error |= kAlert;
  return status_packet(static_cast<std::uint8_t>(id), error, data);
}

Bytes Bus::feed(std::span<const std::uint8_t> bytes) {
  Bytes reply;
  for (const Packet& p : decoder_.feed(bytes)) {
    const Bytes r = execute(p);
    reply.insert(reply.end(), r.begin(), r.end());
  }
  for (std::uint8_t id : decoder_.take_crc_failures())
    if (has(id)) {
      const Bytes r = status(id, kCrcError);
      reply.insert(reply.end(), r.begin(), r.end());
    }
  return reply;
}

Bytes Bus::execute(const Packet& p) {
  if (p.is_status()) return {};  // another device's answer on the shared line
  const bool broadcast = p.id == kBroadcast;
  if (!broadcast && !has(p.id)) return {};
  for (auto& [id, heard] : servos_)
    if (broadcast || id == p.id) heard.silent = 0;  // heard from the host
  const auto& a = p.params;
  auto u16 = [&](std::size_t i) { return static_cast<std::uint16_t>(a[i] | (a[i + 1] << 8)); };
  Bytes reply;
  auto answer = [&](int id, std::uint8_t error, std::span<const std::uint8_t> data = {}) {
    const Bytes r = status(id, error, data);
    reply.insert(reply.end(), r.begin(), r.end());
  };
  auto table_slice = [&](int id, std::uint16_t address, std::uint16_t length) -> std::span<const std::uint8_t> {
    const auto& t = servo(id).table;
    if (address + static_cast<std::size_t>(length) > t.size()) return {};
    return std::span(t).subspan(address, length);
  };
  switch (p.instruction) {
    case kPing:
      for (int id : broadcast ? ids() : std::vector<int>{p.id}) {
        const auto& t = servo(id).table;
        const Bytes data{t[kModelNumber], t[kModelNumber + 1], t[kFirmwareVersion]};
        answer(id, 0, data);
      }
      return reply;
    case kRead: {
      if (broadcast) return {};
      if (a.size() != 4) {
        answer(p.id, kDataLengthError);
        return reply;
      }
      const auto data = table_slice(p.id, u16(0), u16(2));
      if (data.empty())
        answer(p.id, kAccessError);
      else
        answer(p.id, 0, data);
      return reply;
    }
    case kWrite: {
      if (a.size() < 3) {
        if (!broadcast) answer(p.id, kDataLengthError);
        return reply;
      }
      for (int id : broadcast ? ids() : std::vector<int>{p.id}) {
        const std::uint8_t err = write_table(servo(id), u16(0), std::span(a).subspan(2));
        if (!broadcast) answer(id, err);
      }
      return reply;
    }
    case kSyncWrite: {
      if (!broadcast || a.size() < 4) return {};
      const std::uint16_t address = u16(0), length = u16(2);
      if (length == 0 || (a.size() - 4) % (length + 1) != 0) return {};
      for (std::size_t i = 4; i < a.size(); i += length + 1u)
        if (has(a[i])) write_table(servo(a[i]), address, std::span(a).subspan(i + 1, length));  // no answer
      ++sync_writes_;
      return {};
    }
    case kSyncRead: {
      if (!broadcast || a.size() < 5) return {};
      const std::uint16_t address = u16(0), length = u16(2);
      for (std::size_t i = 4; i < a.size(); ++i) {
        if (!has(a[i])) continue;
        const auto data = table_slice(a[i], address, length);
        if (data.empty())
          answer(a[i], kAccessError);
        else
          answer(a[i], 0, data);
      }
      return reply;
    }
    default:
      if (!broadcast) answer(p.id, kInstructionError);
      return reply;
  }
}

}  // namespace gazelab::dynamixel
