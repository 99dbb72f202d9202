#include "gazelab/hw/line_faults.hpp"

#include <algorithm>
#include <cstdio>

namespace gazelab {
namespace {

std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g s", s);
  return b;
}

// seconds from now on the steady clock
std::chrono::steady_clock::time_point later(double seconds) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

std::string fault_name(LineFault::Kind kind) {
  switch (kind) {
    case LineFault::Kind::drop:
      return "drop";
    case LineFault::Kind::corrupt:
      return "corrupt";
    case LineFault::Kind::duplicate:
      return "duplicate";
    case LineFault::Kind::delay:
      return "delay";
    case LineFault::Kind::stall:
      return "stall";
    case LineFault::Kind::close:
      return "close";
  }
  return "?";
}

std::string direction_name(LineFault::Direction on) {
  return on == LineFault::Direction::commands ? "commands" : "replies";
}

std::string describe(const LineFault& f) {
  const std::string from = " from " + seconds_text(f.at);
  switch (f.kind) {
    case LineFault::Kind::stall:
      return "stall " + seconds_text(f.seconds) + from;
    case LineFault::Kind::close:
      return "close at " + seconds_text(f.at);
    default: {
      std::string what = direction_name(f.on);
      if (f.times == 1) what = f.on == LineFault::Direction::commands ? "command" : "reply";
      return fault_name(f.kind) + " " + std::to_string(f.times) + " " + what +
             (f.kind == LineFault::Kind::delay ? " by " + seconds_text(f.seconds) : "") + from;
    }
  }
}

FaultyTransport::FaultyTransport(std::unique_ptr<ByteTransport> line, std::vector<LineFault> faults, std::uint64_t seed,
                                 std::function<double()> clock)
    : line_(std::move(line)),
      faults_(std::move(faults)),
      hits_(faults_.size()),
      rng_(seed, "line faults"),
      clock_(std::move(clock)),
      stall_ends_(faults_.size()) {}

double FaultyTransport::now() const {
  return clock_ ? clock_() : std::chrono::duration<double>(Clock::now() - made_).count();
}

bool FaultyTransport::closed(double t) {
  for (size_t i = 0; i < faults_.size(); ++i)
    if (faults_[i].kind == LineFault::Kind::close && t >= faults_[i].at - 1e-9) {
      ++hits_[i].transfers;  // a transfer refused
      return true;
    }
  return false;
}

bool FaultyTransport::stalled(double t, size_t bytes) {
  for (size_t i = 0; i < faults_.size(); ++i) {
    const LineFault& f = faults_[i];
    if (f.kind != LineFault::Kind::stall || t < f.at - 1e-9) continue;
    // Its length is wall time: in lockstep the run's clock stands still while a backend waits out the stall.
    if (!stall_ends_[i]) stall_ends_[i] = later(f.seconds);
    if (Clock::now() < *stall_ends_[i]) {
      ++hits_[i].transfers;
      hits_[i].bytes += static_cast<long>(bytes);
      return true;
    }
  }
  return false;
}

int FaultyTransport::take(LineFault::Direction on, double t, size_t bytes) {
  for (size_t i = 0; i < faults_.size(); ++i) {
    const LineFault& f = faults_[i];
    if (f.both_ways() || f.on != on || t < f.at - 1e-9 || hits_[i].transfers >= f.times) continue;
    ++hits_[i].transfers;
    hits_[i].bytes += static_cast<long>(bytes);
    return static_cast<int>(i);
  }
  return -1;
}

void FaultyTransport::corrupt(std::vector<std::uint8_t>& bytes) {
  if (bytes.empty()) return;
  const auto at = std::min(bytes.size() - 1, static_cast<size_t>(rng_.uniform(0.0, static_cast<double>(bytes.size()))));
  const int bit = std::min(7, static_cast<int>(rng_.uniform(0.0, 8.0)));
  bytes[at] = static_cast<std::uint8_t>(bytes[at] ^ (1u << bit));
}

void FaultyTransport::pass_down(std::span<const std::uint8_t> bytes) {
  if (!late_out_.empty()) {  // behind delayed bytes on the line
    late_out_.emplace_back(late_out_.back().first, std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    return release_due();
  }
  line_->write(bytes);
}

void FaultyTransport::release_due() {
  while (!late_out_.empty() && late_out_.front().first <= Clock::now()) {
    line_->write(late_out_.front().second);
    late_out_.pop_front();
  }
}

std::string FaultyTransport::sent_text() const {
  std::string out;
  char b[32];
  for (size_t w = 0; w < writes_.size(); ++w) {
    std::snprintf(b, sizeof b, "%.6f", writes_[w].t);
    out += b;
    const size_t end = w + 1 < writes_.size() ? writes_[w + 1].offset : sent_.size();
    for (size_t i = writes_[w].offset; i < end; ++i) {
      std::snprintf(b, sizeof b, " %02X", sent_[i]);
      out += b;
    }
    out += "\n";
  }
  return out;
}

void FaultyTransport::write(std::span<const std::uint8_t> bytes) {
  const double t = now();
  writes_.push_back({t, sent_.size()});
  sent_.insert(sent_.end(), bytes.begin(), bytes.end());
  if (closed(t)) throw TransportError(describe() + ": the line is gone (injected fault: close)");
  release_due();
  if (stalled(t, bytes.size())) return;  // lost on a line that carries nothing
  const int i = take(LineFault::Direction::commands, t, bytes.size());
  if (i < 0) return pass_down(bytes);
  const LineFault& f = faults_[static_cast<size_t>(i)];
  switch (f.kind) {
    case LineFault::Kind::drop:
      return;
    case LineFault::Kind::corrupt: {
      std::vector<std::uint8_t> copy(bytes.begin(), bytes.end());
      corrupt(copy);
      return pass_down(copy);
    }
    case LineFault::Kind::duplicate:
      pass_down(bytes);
      return pass_down(bytes);
    case LineFault::Kind::delay:
      // Held on the way (an adapter's buffer): the writer goes on, the bytes and all behind them arrive late.
      late_out_.emplace_back(later(f.seconds), std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
      return;
    default:
      return pass_down(bytes);
  }
}

std::vector<std::uint8_t> FaultyTransport::read(size_t n, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  std::vector<std::uint8_t> out;
  for (bool first = true;; first = false) {
    const double t = now();
    if (closed(t)) throw TransportError(describe() + ": the line is gone (injected fault: close)");
    release_due();
    while (!late_.empty() && late_.front().first <= Clock::now()) {
      ready_.push_back(late_.front().second);
      late_.pop_front();
    }
    while (!ready_.empty() && out.size() < n) {
      out.push_back(ready_.front());
      ready_.pop_front();
    }
    const auto clock = Clock::now();
    if (out.size() >= n || (!first && clock >= deadline)) return out;
    auto wait = std::max(deadline - clock, Clock::duration::zero());
    if (!late_.empty()) wait = std::min(wait, std::max(late_.front().first - clock, Clock::duration::zero()));
    if (!late_out_.empty()) wait = std::min(wait, std::max(late_out_.front().first - clock, Clock::duration::zero()));
    auto chunk = line_->read(n - out.size(), std::chrono::ceil<std::chrono::milliseconds>(wait));
    if (chunk.empty()) {
      if (Clock::now() >= deadline) return out;
      continue;
    }
    if (stalled(t, chunk.size())) continue;  // lost
    const int i = take(LineFault::Direction::replies, t, chunk.size());
    if (i < 0) {
      ready_.insert(ready_.end(), chunk.begin(), chunk.end());
      continue;
    }
    const LineFault& f = faults_[static_cast<size_t>(i)];
    switch (f.kind) {
      case LineFault::Kind::drop:
        break;
      case LineFault::Kind::corrupt:
        corrupt(chunk);
        ready_.insert(ready_.end(), chunk.begin(), chunk.end());
        break;
      case LineFault::Kind::duplicate:
        ready_.insert(ready_.end(), chunk.begin(), chunk.end());
        ready_.insert(ready_.end(), chunk.begin(), chunk.end());
        break;
      case LineFault::Kind::delay: {
        const auto when = later(f.seconds);
        for (std::uint8_t b : chunk) late_.emplace_back(when, b);
        break;
      }
      default:
        ready_.insert(ready_.end(), chunk.begin(), chunk.end());
    }
  }
}

}  // namespace gazelab
