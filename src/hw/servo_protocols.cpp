#include "gazelab/hw/servo_protocols.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gazelab {

std::array<std::uint8_t, 3> mini_ssc_packet(int servo, int position) {
  if (servo < 0 || servo > 254) throw std::invalid_argument("Mini SSC servo number must be 0..254");
  return {0xFF, static_cast<std::uint8_t>(servo), static_cast<std::uint8_t>(std::clamp(position, 0, 254))};
}

void MiniSscDecoder::feed(std::uint8_t byte) {
  if (byte == 0xFF) {
    if (state_ != State::sync) ++broken_;
    state_ = State::servo;
    return;
  }
  switch (state_) {
    case State::sync:
      ++stray_;
      break;  // data outside a packet: ignored until the next sync
    case State::servo:
      servo_ = byte;
      state_ = State::position;
      break;
    case State::position:
      positions_[servo_] = byte;
      seen_[servo_] = true;
      ++packets_;
      state_ = State::sync;
      break;
  }
}

std::optional<int> MiniSscDecoder::position(int servo) const {
  if (servo < 0 || servo > 254 || !seen_[servo]) return std::nullopt;
  return positions_[servo];
}

namespace maestro {
namespace {

std::vector<std::uint8_t> command(std::uint8_t cmd, std::vector<std::uint8_t> data, std::optional<int> device) {
  std::vector<std::uint8_t> out;
  if (device) {
    if (*device < 0 || *device > 127) throw std::invalid_argument("Maestro device number must be 0..127");
    out = {kPololu, static_cast<std::uint8_t>(*device), static_cast<std::uint8_t>(cmd & 0x7F)};
  } else {
    out = {cmd};
  }
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

std::uint8_t channel_byte(int channel) {
  if (channel < 0 || channel > 127) throw std::invalid_argument("Maestro channel must be 0..127");
  return static_cast<std::uint8_t>(channel);
}

// 14-bit value as two 7-bit data bytes, low first.
std::vector<std::uint8_t> with_value(int channel, int value) {
  if (value < 0 || value > 0x3FFF) throw std::invalid_argument("Maestro value must be 0..16383");
  return {channel_byte(channel), static_cast<std::uint8_t>(value & 0x7F),
          static_cast<std::uint8_t>((value >> 7) & 0x7F)};
}

}  // namespace

std::vector<std::uint8_t> set_target(int channel, int quarter_us, std::optional<int> device) {
  return command(kSetTarget, with_value(channel, quarter_us), device);
}
std::vector<std::uint8_t> set_speed(int channel, int speed, std::optional<int> device) {
  return command(kSetSpeed, with_value(channel, speed), device);
}
std::vector<std::uint8_t> set_acceleration(int channel, int accel, std::optional<int> device) {
  return command(kSetAcceleration, with_value(channel, std::clamp(accel, 0, 255)), device);
}
std::vector<std::uint8_t> get_position(int channel, std::optional<int> device) {
  return command(kGetPosition, {channel_byte(channel)}, device);
}
std::vector<std::uint8_t> get_errors(std::optional<int> device) { return command(kGetErrors, {}, device); }

}  // namespace maestro

namespace {

// Data bytes each compact command takes after its command byte; -1: not a command this emulator knows.
int data_bytes(std::uint8_t cmd) {
  switch (cmd) {
    case maestro::kSetTarget:
    case maestro::kSetSpeed:
    case maestro::kSetAcceleration:
      return 3;
    case maestro::kGetPosition:
      return 1;
    case maestro::kGetMovingState:
    case maestro::kGetErrors:
    case maestro::kGoHome:
      return 0;
    default:
      return -1;
  }
}

}  // namespace

MaestroEmulator::MaestroEmulator(int channels, int device)
    : channels_(static_cast<size_t>(channels)), device_(device) {}

std::vector<std::uint8_t> MaestroEmulator::feed(std::uint8_t byte) {
  if (pololu_ && pololu_stage_ == 1) {
    if (byte & 0x80) {
      protocol_error();
      pololu_ = false;
    } else {
      for_us_ = byte == device_;
      pololu_stage_ = 2;
      return {};
    }
  }
  if (pololu_ && pololu_stage_ == 2) {
    pololu_stage_ = 0;
    if (byte & 0x80) {
      protocol_error();
      pololu_ = false;
    } else {
      byte |= 0x80;  // the Pololu form drops the command's top bit
      packet_ = {byte};
      if (data_bytes(byte) < 0) {
        protocol_error();
        packet_.clear();
        pololu_ = false;
        return {};
      }
      if (data_bytes(byte) == 0) return execute();
      return {};
    }
  }
  if (byte & 0x80) {
    // A command byte: one still waiting for its data was malformed.
    if (!packet_.empty()) protocol_error();
    packet_.clear();
    if (byte == maestro::kPololu) {
      pololu_ = true;
      pololu_stage_ = 1;
      return {};
    }
    pololu_ = false;
    for_us_ = true;
    if (data_bytes(byte) < 0) {
      protocol_error();
      return {};
    }
    packet_ = {byte};
    if (data_bytes(byte) == 0) return execute();
    return {};
  }
  // A data byte.
  if (packet_.empty()) {
    protocol_error();
    return {};
  }
  packet_.push_back(byte);
  if (static_cast<int>(packet_.size()) - 1 == data_bytes(packet_[0])) return execute();
  return {};
}

std::vector<std::uint8_t> MaestroEmulator::execute() {
  std::vector<std::uint8_t> p;
  p.swap(packet_);
  const bool mine = for_us_;
  pololu_ = false;
  for_us_ = true;
  if (!mine) return {};
  auto channel = [&]() -> Channel* {
    if (p[1] >= channels_.size()) {
      protocol_error();
      return nullptr;
    }
    return &channels_[p[1]];
  };
  const int value = p.size() >= 4 ? p[2] | (p[3] << 7) : 0;
  switch (p[0]) {
    case maestro::kSetTarget:
      if (Channel* c = channel()) {
        c->target = value;
        if (c->speed == 0 || c->position == 0) c->position = value;  // unlimited, or the first pulse
      }
      return {};
    case maestro::kSetSpeed:
      if (Channel* c = channel()) c->speed = value;
      return {};
    case maestro::kSetAcceleration:
      if (Channel* c = channel()) c->accel = value;
      return {};
    case maestro::kGetPosition:
      if (Channel* c = channel()) {
        const int pos = static_cast<int>(std::lround(c->position));
        return {static_cast<std::uint8_t>(pos & 0xFF), static_cast<std::uint8_t>((pos >> 8) & 0xFF)};
      }
      return {};
    case maestro::kGetMovingState: {
      bool moving = false;
      for (const auto& c : channels_) moving = moving || std::lround(c.position) != c.target;
      return {static_cast<std::uint8_t>(moving)};
    }
    case maestro::kGetErrors: {
      const std::uint16_t e = errors_;
      errors_ = 0;  // reading clears
      return {static_cast<std::uint8_t>(e & 0xFF), static_cast<std::uint8_t>(e >> 8)};
    }
    case maestro::kGoHome:
      for (auto& c : channels_) c.target = 0;
      return {};
  }
  return {};
}

void MaestroEmulator::advance(double seconds) {
  for (auto& c : channels_) {
    if (c.target == 0 || c.speed == 0) {
      if (c.target != 0) c.position = c.target;
      continue;
    }
    // Speed is in (0.25 us) per 10 ms. (Acceleration is stored but not modelled: the emulator slews at speed.)
    const double step = c.speed * seconds / 0.01;
    const double err = c.target - c.position;
    c.position += std::clamp(err, -step, step);
  }
}

}  // namespace gazelab
