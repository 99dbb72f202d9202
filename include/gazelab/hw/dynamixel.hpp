#pragma once
// Dynamixel Protocol 2.0 (X series) at the byte level (../shared/reference/hardware-protocols.md): packets with
// CRC-16 and byte stuffing, the instructions the velocity backend uses (Write, Read, Sync Write, Sync Read), a
// byte-stream decoder that survives garbage, split reads and bad CRCs, and an emulated bus of X-series servos.

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

namespace gazelab::dynamixel {

using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t kBroadcast = 0xFE;
constexpr int kMaxId = 252;

// Instructions, and the status packet's instruction byte.
constexpr std::uint8_t kPing = 0x01, kRead = 0x02, kWrite = 0x03, kReboot = 0x08, kSyncRead = 0x82, kSyncWrite = 0x83,
                       kBulkRead = 0x92, kBulkWrite = 0x93, kStatus = 0x55;

// The status packet's ERR byte: bit 7 is the hardware alert (read Hardware Error Status, 70), bits 0-6 a number.
constexpr std::uint8_t kAlert = 0x80;
constexpr std::uint8_t kResultFail = 1, kInstructionError = 2, kCrcError = 3, kDataRangeError = 4, kDataLengthError = 5,
                       kDataLimitError = 6, kAccessError = 7;
const char* error_name(std::uint8_t error);  // the number's name ("CRC error"); the alert bit is not named

// X-series control table (XM430 and kin). EEPROM (below 64) can be written only with the torque off.
constexpr std::uint16_t kModelNumber = 0, kFirmwareVersion = 6, kId = 7, kBaudRate = 8, kOperatingMode = 11,
                        kVelocityLimit = 44, kTorqueEnable = 64, kHardwareErrorStatus = 70, kBusWatchdog = 98,
                        kGoalVelocity = 104, kGoalPosition = 116, kPresentVelocity = 128, kPresentPosition = 132;
constexpr std::uint8_t kVelocityMode = 1, kPositionMode = 3, kExtendedPositionMode = 4;

// Units: velocity 0.229 rpm a unit; position 4096 ticks a revolution.
constexpr double kRpmPerUnit = 0.229;
constexpr double kTicksPerRev = 4096.0;
constexpr double kTicksPerSecondPerUnit = kRpmPerUnit * kTicksPerRev / 60.0;  // 15.63 ticks/s a velocity unit

// The longest LEN the decoder accepts: anything longer is taken for garbage (a Sync Read of all 253 IDs is 260).
constexpr std::size_t kMaxLength = 1024;

// CRC-16, polynomial 0x8005, MSB first, init 0, no final XOR.
std::uint16_t crc16(std::span<const std::uint8_t> bytes);
// FF FF FD -> FF FF FD FD, and back.
Bytes stuff(std::span<const std::uint8_t> bytes);
Bytes unstuff(std::span<const std::uint8_t> bytes);

// FF FF FD 00 ID LEN_L LEN_H INST PARAM... CRC_L CRC_H, INST..PARAM stuffed; LEN = stuffed (INST + params) + 2.
Bytes packet(std::uint8_t id, std::uint8_t instruction, std::span<const std::uint8_t> params);
// A status packet: INST 0x55, then ERR, then the data.
Bytes status_packet(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> data);

// Little-endian values, signed where the control table's are.
std::array<std::uint8_t, 2> le16(std::uint16_t v);
std::array<std::uint8_t, 4> le32(std::int32_t v);
std::int32_t int32_at(std::span<const std::uint8_t> bytes, std::size_t offset);

Bytes ping(std::uint8_t id);
Bytes write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data);
Bytes read(std::uint8_t id, std::uint16_t address, std::uint16_t length);
// One packet to FE: address, length, then ID + length bytes for each entry (each entry's data must be length long).
Bytes sync_write(std::uint16_t address, std::uint16_t length,
                 const std::vector<std::pair<std::uint8_t, Bytes>>& entries);
// One packet to FE; every ID answers with its own status packet, in the order asked.
Bytes sync_read(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids);

// A decoded packet, unstuffed. For a status packet, params()[0] is ERR and data() what follows it.
struct Packet {
  std::uint8_t id = 0;
  std::uint8_t instruction = 0;
  Bytes params;
  bool is_status() const { return instruction == kStatus; }
  std::uint8_t error() const { return is_status() && !params.empty() ? params[0] : 0; }
  std::span<const std::uint8_t> data() const {
    return is_status() && !params.empty() ? std::span(params).subspan(1) : std::span(params);
  }
};

// A byte-stream state machine: finds FF FF FD 00, waits for LEN bytes, checks the CRC. Garbage before a header is
// dropped; a bad CRC or an impossible LEN drops the first header byte and it searches again from the next one.
class Decoder {
 public:
  std::vector<Packet> feed(std::span<const std::uint8_t> bytes);
  std::size_t pending() const { return buffer_.size(); }  // bytes held towards a packet not yet complete
  long crc_errors() const { return crc_errors_; }
  long discarded() const { return discarded_; }  // bytes dropped while searching for a header
  // The IDs of packets rejected for their CRC since the last call (a device answers those with a CRC error).
  std::vector<std::uint8_t> take_crc_failures();
  void clear() { buffer_.clear(); }

 private:
  Bytes buffer_;
  std::vector<std::uint8_t> crc_failed_;
  long crc_errors_ = 0;
  long discarded_ = 0;
};

// A bus of X-series servos as seen from the line: each ID keeps a control table (Operating Mode, Velocity Limit,
// Torque Enable, Goal Velocity, Present Velocity and Position, ...) and answers Ping, Read, Write and Sync Read
// with status packets (CRC, stuffing) and applies Sync Write, as the servos do: EEPROM writes refused while the
// torque is on, Goal Velocity beyond the Velocity Limit refused (Data Limit Error; in a Sync Write, which gets no
// answer, it is silently dropped), a unicast packet with a bad CRC answered with a CRC error.
// In velocity mode with the torque on, advance() integrates Present Position from Goal Velocity (at once: the
// profile acceleration is not modelled), unless set_present() has taken the servo over (hardware in the loop).
// Only velocity mode moves: the other modes are stored, not modelled.
// Bus Watchdog (98, RAM, units of 20 ms; 0 off): a servo that gets no instruction packet for longer stops (Goal
// Velocity 0), Bus Watchdog reads 255 (the error) and Goal Velocity refuses writes until 0 is written to it.
class Bus {
 public:
  explicit Bus(std::vector<int> ids, std::uint16_t model_number = 1020 /* XM430-W350 */,
               std::int32_t velocity_limit = 350);
  Bytes feed(std::span<const std::uint8_t> bytes);  // the reply bytes they ask for
  void advance(double seconds);

  bool has(int id) const { return servos_.count(id) > 0; }
  std::vector<int> ids() const;
  bool torque(int id) const;
  std::uint8_t operating_mode(int id) const;
  std::int32_t goal_velocity(int id) const;  // raw units of 0.229 rpm, as written
  std::int32_t present_velocity(int id) const;
  std::int32_t present_position(int id) const;  // ticks, multi-turn
  // Hardware in the loop: what the servo's encoder reads from now on (raw units), instead of integrating.
  void set_present(int id, std::int32_t position, std::int32_t velocity);
  void set_hardware_error(int id, std::uint8_t bits);  // Hardware Error Status; sets the alert bit in replies
  bool watchdog_tripped(int id) const { return servo(id).table[kBusWatchdog] == 0xFF; }
  long sync_writes() const { return sync_writes_; }  // Sync Write packets applied
  long crc_errors() const { return decoder_.crc_errors(); }
  long discarded() const { return decoder_.discarded(); }  // bytes skipped to the next header

 private:
  struct Servo {
    std::array<std::uint8_t, 256> table{};
    double position = 0;    // ticks, with the fraction the table's integer drops
    bool external = false;  // set_present() drives it
    double silent = 0;      // s since its last instruction packet (the Bus Watchdog's count)
  };
  Servo& servo(int id);
  const Servo& servo(int id) const;
  std::uint8_t write_table(Servo& s, std::uint16_t address, std::span<const std::uint8_t> data);  // ERR
  Bytes status(int id, std::uint8_t error, std::span<const std::uint8_t> data = {}) const;
  Bytes execute(const Packet& p);

  std::map<int, Servo> servos_;
  Decoder decoder_;
  long sync_writes_ = 0;
};

}  // namespace gazelab::dynamixel
