#pragma once
// Byte-level encoders and decoders of the Mini SSC II and Pololu Maestro serial protocols
// (../shared/reference/hardware-protocols.md), and device emulators that answer as the boards do.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace gazelab {

// Mini SSC II: FF servo position; servo and position 0..254 (255 is the sync byte, never data).
std::array<std::uint8_t, 3> mini_ssc_packet(int servo, int position);

// Decodes a Mini SSC byte stream as the board does: any FF restarts a packet.
class MiniSscDecoder {
 public:
  void feed(std::uint8_t byte);
  std::optional<int> position(int servo) const;  // last position received, none before the first
  long packets() const { return packets_; }
  long broken() const { return broken_; }  // packets cut short by a sync byte (the board starts again)
  long stray() const { return stray_; }    // data bytes outside a packet, ignored

 private:
  enum class State { sync, servo, position } state_ = State::sync;
  int servo_ = 0;
  std::array<int, 255> positions_{};
  std::array<bool, 255> seen_{};
  long packets_ = 0, broken_ = 0, stray_ = 0;
};

namespace maestro {
constexpr std::uint8_t kSetTarget = 0x84, kSetSpeed = 0x87, kSetAcceleration = 0x89, kGetPosition = 0x90,
                       kGetMovingState = 0x93, kGetErrors = 0xA1, kGoHome = 0xA2, kPololu = 0xAA;
constexpr std::uint16_t kErrorProtocol = 1 << 4;  // Serial protocol error

// Compact protocol commands; with device set, the Pololu form AA device cmd&7F data...
std::vector<std::uint8_t> set_target(int channel, int quarter_us, std::optional<int> device = std::nullopt);
std::vector<std::uint8_t> set_speed(int channel, int speed, std::optional<int> device = std::nullopt);
std::vector<std::uint8_t> set_acceleration(int channel, int accel, std::optional<int> device = std::nullopt);
std::vector<std::uint8_t> get_position(int channel, std::optional<int> device = std::nullopt);
std::vector<std::uint8_t> get_errors(std::optional<int> device = std::nullopt);
}  // namespace maestro

// A Maestro as seen from its serial line: targets, speed-limited slewing of each channel's position, replies to
// Get Position and Get Errors, and the protocol-error bit for malformed input. Time advances by advance().
class MaestroEmulator {
 public:
  explicit MaestroEmulator(int channels = 24, int device = 12);
  // Consumes bytes; returns the reply bytes they ask for.
  std::vector<std::uint8_t> feed(std::uint8_t byte);
  void advance(double seconds);
  int target(int channel) const { return channels_.at(channel).target; }
  int position(int channel) const { return static_cast<int>(channels_.at(channel).position); }
  std::uint16_t errors() const { return errors_; }
  long protocol_errors() const { return protocol_errors_; }  // malformed input seen (each sets the error bit)

 private:
  struct Channel {
    int target = 0;  // quarter-us, 0 = no pulses
    double position = 0;
    int speed = 0;  // (0.25 us) / (10 ms), 0 = unlimited
    int accel = 0;
  };
  std::vector<std::uint8_t> execute();
  void protocol_error() {
    errors_ |= maestro::kErrorProtocol;
    ++protocol_errors_;
  }

  std::vector<Channel> channels_;
  int device_;
  std::uint16_t errors_ = 0;
  long protocol_errors_ = 0;
  std::vector<std::uint8_t> packet_;  // command byte then data bytes
  bool pololu_ = false;               // inside AA device ...
  int pololu_stage_ = 0;              // 1: device expected, 2: command expected
  bool for_us_ = true;
};

}  // namespace gazelab
