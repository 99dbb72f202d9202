#pragma once
// Serial servo backends behind Actuators: Mini SSC II and Pololu Maestro, each over a ByteTransport, with a
// per-joint calibration from the rig file; and threads that run the device emulators on a pseudo-terminal.

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "gazelab/core/actuators.hpp"
#include "gazelab/hw/byte_transport.hpp"
#include "gazelab/hw/servo_protocols.hpp"

namespace gazelab {

// How one joint maps onto its channel: device value = neutral + direction * per_degree * angle_deg, or through a
// table of (angle_deg, value) pairs (the linkage's non-linearity), linear between entries.
struct JointCalibration {
  JointName joint;
  int channel = 0;
  double neutral = 127.0;   // Mini SSC ticks, or Maestro microseconds
  double direction = 1.0;   // +1 or -1
  double per_degree = 1.0;  // ticks or microseconds per degree
  std::vector<std::pair<double, double>> table = {};
  int line = 0;  // where the rig file maps it, for messages

  double to_device(double angle_rad) const;
  double to_joint(double value) const;  // rad
};

class SerialServoBackend : public Actuators {
 public:
  // limits: each joint's range and speed (from the URDF); a joint without calibration or limits is refused.
  SerialServoBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                     std::vector<JointCapabilities> limits, double device_min, double device_max);
  std::vector<JointCapabilities> capabilities() const override;
  std::vector<JointState> read() override;
  void stop() override;
  ByteTransport& transport() { return *transport_; }
  long packets_sent() const { return packets_sent_; }  // command packets written so far

 protected:
  struct Joint {
    JointCalibration cal;
    JointCapabilities caps;
    double commanded = 0.0;  // rad, last value sent
    bool sent = false;
  };
  // The device value for a joint angle: clamped to the joint's limits first, then to the device's range.
  int device_value(const Joint& j, double angle) const;
  Joint& joint(const JointName& name);

  std::unique_ptr<ByteTransport> transport_;
  std::vector<Joint> joints_;
  double device_min_, device_max_;
  long packets_sent_ = 0;
};

// Mini SSC II: one-way, FF servo position. Channels across chained boards are just servo numbers 0..15.
class MiniSscBackend : public SerialServoBackend {
 public:
  MiniSscBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                 std::vector<JointCapabilities> limits);
  void write(const std::vector<JointCommand>& commands) override;
};

// Pololu Maestro, compact protocol (or the Pololu form with a device number). Calibration values are in
// microseconds; the wire carries quarter-microseconds. read() asks the board for each channel's position.
class MaestroBackend : public SerialServoBackend {
 public:
  MaestroBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                 std::vector<JointCapabilities> limits, std::optional<int> device = std::nullopt);
  void write(const std::vector<JointCommand>& commands) override;
  std::vector<JointState> read() override;
  void set_speed(const JointName& joint, int speed);  // (0.25 us) / (10 ms), 0 = unlimited
  std::uint16_t errors();                             // Get Errors (reading clears them)

 private:
  std::optional<int> device_;
};

// Runs a device emulator on the device end of a pty until stopped or until the host end closes.
class EmulatorThread {
 public:
  enum class Kind { mini_ssc, maestro };
  EmulatorThread(Kind kind, std::unique_ptr<PtyTransport> device, int maestro_device = 12);
  ~EmulatorThread();
  std::optional<int> mini_ssc_position(int servo) const;
  int maestro_target(int channel) const;
  int maestro_position(int channel) const;
  long packets() const;

 private:
  void loop();
  Kind kind_;
  std::unique_ptr<PtyTransport> device_;
  mutable std::mutex mutex_;
  MiniSscDecoder mini_ssc_;
  MaestroEmulator maestro_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace gazelab
