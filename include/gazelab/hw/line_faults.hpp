#pragma once
// Faults on a serial line, injected between a backend and its line: what a flaky cable, a noisy bus or a USB
// adapter that hangs does to the bytes. The backend and the device at the far end see only what the faults leave;
// the layer keeps every byte the backend wrote (what it sent, before any fault) and counts what each fault did.

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/core/rng.hpp"
#include "gazelab/hw/byte_transport.hpp"

namespace gazelab {

struct LineFault {
  enum class Kind {
    drop,       // a transfer never arrives
    corrupt,    // one bit of one byte of a transfer flips
    duplicate,  // a transfer arrives twice
    delay,      // a transfer arrives `seconds` late (what follows it on the line, after it)
    stall,      // the line carries nothing, either way, for `seconds` (of wall time, from the first transfer it hits)
    close,      // the line is gone for good: every later write and read fails
  };
  enum class Direction { commands, replies };  // host to device, or back
  Kind kind = Kind::drop;
  Direction on = Direction::commands;  // drop, corrupt, duplicate, delay (stall and close cut both ways)
  double at = 1.0;                     // s on the run's clock: the first transfer at or after it is hit
  int times = 1;                       // drop, corrupt, duplicate, delay: how many transfers it hits
  double seconds = 0.1;                // delay: how late; stall: how long
  int line = 0;                        // where the rig file gives it, for messages

  bool both_ways() const { return kind == Kind::stall || kind == Kind::close; }
};
std::string fault_name(LineFault::Kind kind);
std::string direction_name(LineFault::Direction on);
std::string describe(const LineFault& fault);  // "corrupt 3 replies from 1 s", "stall 0.5 s from 1 s"

// A transfer is one write, or the bytes one read of the line below brings in.
class FaultyTransport : public ByteTransport {
 public:
  // clock: seconds on the run's clock (the simulated one in lockstep), for `at`; none: since the layer was made.
  FaultyTransport(std::unique_ptr<ByteTransport> line, std::vector<LineFault> faults, std::uint64_t seed,
                  std::function<double()> clock = nullptr);
  void write(std::span<const std::uint8_t> bytes) override;
  std::vector<std::uint8_t> read(size_t n, std::chrono::milliseconds timeout) override;
  std::string describe() const override { return line_->describe(); }

  void set_clock(std::function<double()> clock) { clock_ = std::move(clock); }
  const std::vector<LineFault>& faults() const { return faults_; }
  // Per fault, in the rig's order: the transfers it hit and the bytes they held.
  struct Hits {
    long transfers = 0;
    long bytes = 0;
  };
  const std::vector<Hits>& hits() const { return hits_; }
  const std::vector<std::uint8_t>& sent() const { return sent_; }  // every byte the backend wrote, as written
  // Where each write began in sent(), and when (the run's clock).
  struct Write {
    double t;
    size_t offset;
  };
  const std::vector<Write>& writes() const { return writes_; }
  // sent() one write a line: the time, then the bytes in hex ("0.5225 FF 00 7F"): the wire as the backend drove it.
  std::string sent_text() const;

 private:
  using Clock = std::chrono::steady_clock;
  double now() const;
  bool closed(double t);
  bool stalled(double t, size_t bytes);
  // The fault (index) that takes this transfer in direction on, counting it; -1: none.
  int take(LineFault::Direction on, double t, size_t bytes);
  void corrupt(std::vector<std::uint8_t>& bytes);
  void pass_down(std::span<const std::uint8_t> bytes);
  void release_due();  // delayed commands whose time has come go down the line

  std::unique_ptr<ByteTransport> line_;
  std::vector<LineFault> faults_;
  std::vector<Hits> hits_;
  Rng rng_;
  std::function<double()> clock_;
  Clock::time_point made_ = Clock::now();
  std::vector<std::uint8_t> sent_;
  std::vector<Write> writes_;
  std::deque<std::uint8_t> ready_;                                                // brought in, not yet read
  std::deque<std::pair<Clock::time_point, std::uint8_t>> late_;                   // delayed replies, when they arrive
  std::deque<std::pair<Clock::time_point, std::vector<std::uint8_t>>> late_out_;  // delayed commands, and after them
  std::vector<std::optional<Clock::time_point>> stall_ends_;                      // per stall, once it has begun
};

}  // namespace gazelab
