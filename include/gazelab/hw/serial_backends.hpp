#pragma once
// Serial backends behind Actuators: Mini SSC II, Pololu Maestro, Dynamixel X series (velocity mode) and Sony VISCA
// PTZ cameras, each over a ByteTransport, with a per-joint calibration from the rig file; and threads that run the
// device emulators on a pseudo-terminal.

#include <array>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "gazelab/core/actuators.hpp"
#include "gazelab/core/head.hpp"
#include "gazelab/hw/byte_transport.hpp"
#include "gazelab/hw/dynamixel.hpp"
#include "gazelab/hw/servo_protocols.hpp"
#include "gazelab/hw/visca.hpp"

namespace gazelab {

// How one joint maps onto its channel: device value = neutral + direction * per_degree * angle_deg, or through a
// table of (angle_deg, value) pairs (the linkage's non-linearity), linear between entries. For a Dynamixel the
// channel is the servo's ID, neutral the Present Position (ticks) at 0 deg and per_degree ticks per joint degree
// (4096/360 when the servo drives the joint directly; times the ratio of a gear between them). For a VISCA camera the
// channel is the camera's address and axis the one of its axes the joint is (pan, tilt or zoom), neutral the
// position (counts) at 0 deg and per_degree counts per joint degree (13.33 on an EVI-D70); a zoom joint has no
// calibration (0 wide, 1 optical tele).
struct JointCalibration {
  JointName joint;
  int channel = 0;
  double neutral = 127.0;   // Mini SSC ticks, or Maestro microseconds
  double direction = 1.0;   // +1 or -1
  double per_degree = 1.0;  // ticks or microseconds per degree
  std::vector<std::pair<double, double>> table = {};
  int line = 0;             // where the rig file maps it, for messages
  Axis axis = Axis::other;  // VISCA: which axis of the camera

  double to_device(double angle_rad) const;
  double to_joint(double value) const;  // rad
  // Rates through the linear calibration (a table has none): device values per second for rad/s, and back.
  double to_device_rate(double rad_per_s) const;
  double to_joint_rate(double per_s) const;  // rad/s
};

// The whole device step nearest to value that lies between the device values a and b (a joint's two limits, in
// either order): rounding next to a limit gives the last step inside it, never half a step past it.
long step_within(double value, double a, double b);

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
  // What went wrong on the line as the backend saw it, by name (crc_errors, reply_timeouts, ...), and what it did
  // about it (retries, resyncs); a one-way board sees nothing.
  virtual std::map<std::string, long> line_errors() const { return line_errors_; }
  // How often a request whose answer was lost or garbled is sent again before the line counts as failed.
  void set_retries(int retries) { retries_ = retries; }
  // What `gazelab hw probe` prints once the port is open: what the board tells of itself and its joints when asked
  // over the line (by default each joint's position as read() answers).
  virtual void probe(std::ostream& out);
  // Whether the board can be asked where its servos are; one that cannot (one-way) leaves the safety layer to
  // assume a pose.
  virtual bool answers() const { return true; }

 protected:
  struct Joint {
    JointCalibration cal;
    JointCapabilities caps;
    double commanded = 0.0;  // rad, last value sent (velocity backends: rad/s)
    bool sent = false;
  };
  // The device step for an angle (steps_per_unit device steps per calibration unit: 4 on a Maestro, whose
  // calibration is in microseconds and whose steps are quarters), inside the joint's limits and the device's range.
  int device_value(const Joint& j, double angle, double steps_per_unit = 1.0) const;
  Joint& joint(const JointName& name);
  void count(const std::string& what, long n = 1) { line_errors_[what] += n; }
  // Reads and throws away whatever has come in and nothing waits for (late or doubled replies): the next answer
  // read is the one to the next request. Counted as stray_bytes.
  void drain();

  std::unique_ptr<ByteTransport> transport_;
  std::vector<Joint> joints_;
  double device_min_, device_max_;
  long packets_sent_ = 0;
  std::map<std::string, long> line_errors_;
  int retries_ = 2;
};

// Mini SSC II: one-way, FF servo position. Channels across chained boards are just servo numbers 0..15.
class MiniSscBackend : public SerialServoBackend {
 public:
  MiniSscBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                 std::vector<JointCapabilities> limits);
  void write(const std::vector<JointCommand>& commands) override;
  void probe(std::ostream& out) override;  // nothing can answer, nothing is sent
  bool answers() const override { return false; }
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
  void probe(std::ostream& out) override;             // its error bits and each channel's position

 private:
  std::optional<int> device_;
};

// Dynamixel Protocol 2.0, X series in velocity mode (Operating Mode 1). The constructor sets every mapped ID up
// (Torque Enable off, Operating Mode velocity, Goal Velocity 0, Torque Enable on, each Write's status checked) and
// reads its Velocity Limit. Joints take velocity commands only and report position and velocity. write() sends one
// Sync Write of Goal Velocity for every mapped joint (the ones not named keep their last rate); read() one Sync
// Read of Present Velocity and Present Position (128..135). A missing or bad answer is a TransportError naming the
// port (and the ID). stop() and the destructor send Goal Velocity 0: the servos' velocity loops hold them still
// under torque; velocity mode has no position hold.
class DynamixelBackend : public SerialServoBackend {
 public:
  // reply_timeout 0: 20 ms plus twice the longest reply's time on the wire at baud. watchdog: each servo's Bus
  // Watchdog (address 98, rounded up to 20 ms; 0 off): a servo that hears nothing from the host for that long
  // stops by itself, so a dead host or a pulled cable cannot leave the head turning at its last rate. The set-up
  // clears a watchdog error left from before.
  DynamixelBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
                   std::vector<JointCapabilities> limits, int baud = 57600,
                   std::chrono::milliseconds reply_timeout = std::chrono::milliseconds(0),
                   std::chrono::milliseconds watchdog = std::chrono::milliseconds(100));
  ~DynamixelBackend() override;
  void write(const std::vector<JointCommand>& commands) override;
  std::vector<JointState> read() override;
  void stop() override;
  std::chrono::milliseconds reply_timeout() const { return reply_timeout_; }
  std::int32_t velocity_limit(const JointName& joint);  // raw units, as the servo reported it
  long crc_errors() const { return crc_errors_; }       // bad status packets seen (each one fails its request)
  void probe(std::ostream& out) override;               // each servo's position, velocity and velocity limit

 private:
  void send_goals();
  void set_watchdog(std::uint8_t id, std::uint8_t units);  // Bus Watchdog, 20 ms units (0: off, and clears an error)
  // Sends a request and collects one status packet from each of ids, in that order; throws TransportError. An
  // answer lost or garbled on the line (no answer in time, a bad CRC, a packet from another ID, a servo that saw a
  // bad CRC) is asked for again, as often as set_retries says (twice by default), after what is left on the line is
  // drained, each try waiting twice as long as the one before.
  std::vector<dynamixel::Packet> transact(const dynamixel::Bytes& request, const std::vector<std::uint8_t>& ids,
                                          std::size_t data_bytes, const char* what);
  std::vector<dynamixel::Packet> transact_once(const dynamixel::Bytes& request, const std::vector<std::uint8_t>& ids,
                                               std::size_t data_bytes, const char* what,
                                               std::chrono::milliseconds timeout);
  std::vector<std::int32_t> limit_;  // per joint, raw
  std::vector<std::int32_t> goal_;   // per joint, raw, last sent
  std::chrono::milliseconds reply_timeout_;
  long crc_errors_ = 0;
  std::uint8_t watchdog_units_ = 0;  // Bus Watchdog, 20 ms units (0 off)
  bool rearm_ = false;               // stopped: the bus may have fallen silent past the watchdog since
};

// Sony VISCA PTZ cameras (EVI-D70) daisy-chained at addresses 1..7 on one RS-232 line at 9600 baud. Each joint is one
// axis of one camera (see JointCalibration): pan and tilt through the linear calibration, zoom normalised (z ->
// position round(z * 0x4000), linear). The constructor sends Address Set (a line with fewer cameras than the rig maps
// is refused), IF_Clear to each mapped camera, and asks each where it stands.
// write() keeps the newest target per camera (a newer one replaces one not yet sent) and sends it when the camera has
// a free socket: one Pan-tilt Absolute for its pan and tilt (at the command's speed for position_speed, the joint's
// top speed for position, through the speed table of visca.hpp; an axis no joint maps stays where it was found) and
// one Zoom Direct; a target already sent is not sent again. A camera never holds more commands than its two sockets:
// each command waits for its ACK (or error) before anything else goes on the line, and its socket counts as busy
// until its Completion (or a Cancel). read() asks each camera for its pan-tilt and its zoom position; velocities are
// the difference between two reads. Every error reply, an answer that does not parse and a missing answer are
// TransportErrors naming the port, the camera and the command.
// Positions are clamped to the URDF's limits but, unlike a servo board's, not to the device's range: a D70 refuses
// what it cannot reach (not executable) and says so, and a rig whose calibration maps the head's range past the
// camera's is told at once instead of stopping short in silence. stop() cancels what each camera's sockets hold,
// sends Pan-tilt Stop and asks where the cameras stopped: the next targets start from there. The destructor sends the
// targets still waiting for a socket (the rest pose, as a run ends) once sockets free up, waiting a second at most.
class ViscaBackend : public SerialServoBackend {
 public:
  // reply_timeout 0: 50 ms, plus two video fields (a camera takes commands once a field), plus twice the longest
  // exchange's time on the wire at baud (a Pan-tilt Absolute and its ACK, 18 bytes).
  ViscaBackend(std::unique_ptr<ByteTransport> transport, std::vector<JointCalibration> joints,
               std::vector<JointCapabilities> limits, int baud = 9600,
               std::chrono::milliseconds reply_timeout = std::chrono::milliseconds(0));
  ~ViscaBackend() override;
  void write(const std::vector<JointCommand>& commands) override;
  std::vector<JointState> read() override;
  void stop() override;
  std::chrono::milliseconds reply_timeout() const { return reply_timeout_; }
  std::map<std::string, long> line_errors() const override;  // with malformed_replies and the decoder's stray_bytes
  int cameras_on_line() const { return cameras_on_line_; }   // what Address Set found
  void probe(std::ostream& out) override;                    // the cameras Address Set found, and their positions
  int busy_sockets(int camera) const;                        // sockets holding a command, as the replies tell
  bool waiting(int camera) const;                            // a target not sent yet for want of a socket
  long commands_sent() const { return commands_sent_; }      // commands that took a socket
  long bytes_sent() const { return bytes_sent_; }            // every byte written, as packets_sent() counts packets
  long error_replies() const { return error_replies_; }

 private:
  struct PanTilt {
    std::int16_t pan = 0, tilt = 0;  // counts
    int pan_speed = 1, tilt_speed = 1;
    bool operator==(const PanTilt&) const = default;
  };
  struct Camera {
    int address = 0;
    std::array<int, 3> joint{-1, -1, -1};           // the joint of its pan, tilt and zoom (index into joints_), or -1
    std::array<int, visca::kSockets + 1> socket{};  // what socket y holds: 0 nothing, 1 a pan-tilt move, 2 a zoom
    PanTilt found;                                  // where it stood at the last read
    std::optional<PanTilt> want, sent;
    std::optional<std::uint16_t> want_zoom, sent_zoom;
    // Since when a target has waited with no socket free: a Completion lost on the line leaves a socket counted
    // busy for good, so a wait past kStuck resynchronises the camera.
    std::optional<std::chrono::steady_clock::time_point> blocked_since;
  };
  static constexpr std::chrono::seconds kStuck{5};
  Camera& camera(int address);
  const Camera& camera(int address) const;
  std::string who(int camera) const;  // "camera 1 (left_pan, left_tilt)", for messages
  // Writes packet and reads replies until camera's reply of kind want (or an error from it) comes; every other reply
  // on the way is dispatched (a Completion frees its socket). Throws TransportError when none comes in time.
  visca::Reply exchange(const visca::Bytes& packet, int camera, visca::Reply::Kind want, const std::string& what);
  // A command that takes a socket (holding `use` until its Completion); an error reply throws. A command whose ACK
  // was lost or garbled, or that the camera found garbled (a syntax error), or that found no socket free (buffer
  // full: the count of busy sockets went wrong), resynchronises the camera (resync) and is sent again,
  // as often as set_retries says (twice by default).
  void command(Camera& c, const visca::Bytes& packet, int use, const std::string& what);
  // Starts a camera afresh: drains the line, IF_Clear empties both its sockets and stops its moves; its targets
  // count as not sent. Counted as resyncs.
  void resync(Camera& c);
  void dispatch(const visca::Reply& r, const visca::Bytes& sent);
  [[noreturn]] void fail(int camera, const std::string& what, const visca::Reply& r);
  void poll();   // the replies that have come in by now
  void flush();  // sends what each camera's free sockets allow

  std::vector<Camera> cameras_;
  visca::Decoder decoder_;
  std::chrono::milliseconds reply_timeout_;
  int cameras_on_line_ = 0;
  long commands_sent_ = 0, bytes_sent_ = 0, error_replies_ = 0;
  // Per joint: the last read, for the velocity.
  std::vector<double> read_position_;
  std::vector<std::chrono::steady_clock::time_point> read_at_;
};

// Runs a device emulator on the device end of a pty until stopped or until the host end closes.
class EmulatorThread {
 public:
  enum class Kind { mini_ssc, maestro, dynamixel, visca };
  EmulatorThread(Kind kind, std::unique_ptr<PtyTransport> device, int maestro_device = 12);
  EmulatorThread(std::unique_ptr<PtyTransport> device, dynamixel::Bus bus);  // Kind::dynamixel
  // Kind::visca. The chain's replies come when the line at baud would bring them (see visca_loop); baud 0: as soon
  // as the packet is in, as the other emulators answer.
  EmulatorThread(std::unique_ptr<PtyTransport> device, visca::Chain chain, int baud = 9600);
  ~EmulatorThread();
  Kind kind() const { return kind_; }

  // Protocol-neutral, in joint units through the joint's calibration (hardware in the loop): what the board was
  // last told for the joint's channel (a position on a Mini SSC or Maestro, a rate on a Dynamixel with its torque
  // on, a position at a speed for a VISCA camera's pan or tilt and a position for its zoom), none before that; and
  // what the joint's sensors read (rad, rad/s), fed to a board that reports it (a Dynamixel's Present Position and
  // Velocity, a VISCA camera's positions; the others measure nothing of their own and ignore it).
  std::optional<JointCommand> decoded_command(const JointCalibration& joint) const;
  void report_state(const JointCalibration& joint, double position, double velocity);
  // Hardware in the loop in lockstep: the device's own time (a Maestro's slewing, a Dynamixel's Bus Watchdog) runs
  // on this clock (s) from now on instead of the steady clock. It must outlive the emulator. (Not the VISCA chain,
  // whose line timing is the wall clock's.)
  void follow_clock(const std::atomic<double>* seconds) { clock_ = seconds; }

  std::optional<int> mini_ssc_position(int servo) const;
  int maestro_target(int channel) const;
  int maestro_position(int channel) const;
  // Dynamixel, raw units (0.229 rpm, ticks): Goal Velocity as written (none while the torque is off or for an ID
  // not on the bus); and the encoder readings Sync Read returns from now on (set_present of dynamixel::Bus).
  std::optional<std::int32_t> dynamixel_goal_velocity(int id) const;
  void dynamixel_set_present(int id, std::int32_t position, std::int32_t velocity);
  // Runs f on the emulated bus under the emulator's lock.
  template <class F>
  auto with_dynamixel(F&& f) {
    std::lock_guard lock(mutex_);
    return f(dynamixel_);
  }
  // Runs f on the emulated VISCA chain under the emulator's lock.
  template <class F>
  auto with_visca(F&& f) {
    std::lock_guard lock(mutex_);
    return f(visca_);
  }
  // Command packets decoded: Mini SSC packets, Dynamixel Sync Writes, every VISCA packet (as ViscaBackend counts).
  long packets() const;
  // Bytes read off the line and fed to the device, every one of them decoded by now.
  long bytes_taken() const;
  // What the device noticed on its line, by name: Mini SSC broken_packets (cut short by a sync byte) and
  // stray_bytes; Maestro protocol_errors; Dynamixel crc_errors (instruction packets thrown away) and stray_bytes;
  // VISCA syntax_errors and buffer_full_errors (error replies sent).
  std::map<std::string, long> line_errors() const;

 private:
  void loop();
  void visca_loop();
  Kind kind_;
  std::unique_ptr<PtyTransport> device_;
  mutable std::mutex mutex_;
  MiniSscDecoder mini_ssc_;
  MaestroEmulator maestro_;
  dynamixel::Bus dynamixel_{{}};
  visca::Chain visca_{1};
  int baud_ = 0;
  long bytes_taken_ = 0;
  std::atomic<const std::atomic<double>*> clock_{nullptr};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace gazelab
