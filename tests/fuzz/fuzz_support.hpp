#pragma once
// What the fuzz targets share: a scratch folder for the code that reads files, the rule that bad input is a
// ConfigError (anything else is a finding), and a serial line whose far end answers with the fuzzer's bytes.
//
// Each fuzz_*.cpp defines LLVMFuzzerTestOneInput. Built with -DGAZELAB_FUZZ=ON (clang-14, the asan preset) it links
// libFuzzer and searches; in every build it also links replay_main.cpp, which runs the kept corpus
// (tests/fuzz/corpus/<target>/, every crasher found among it) once: the regression test.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "gazelab/core/error.hpp"
#include "gazelab/hw/byte_transport.hpp"
#include "gazelab/hw/urdf_limits.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace gazelab::fuzz {

// A finding: the message, then abort (libFuzzer keeps the input as a crash).
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) finding(what);
}

// A folder of this process's own, made once: $TMPDIR/gazelab-fuzz-PID, emptied first (one already there was left by
// an earlier process that had this PID, and its files would stand in the way of this one's links) and removed when
// the process exits normally.
inline const std::filesystem::path& scratch() {
  struct Scratch {
    std::filesystem::path dir;
    Scratch() : dir(std::filesystem::temp_directory_path() / ("gazelab-fuzz-" + std::to_string(getpid()))) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
      std::filesystem::create_directories(dir);
    }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

// scratch()/name holding the input's bytes (its folder made).
inline std::filesystem::path write_input(const std::filesystem::path& name, const std::uint8_t* data, size_t size) {
  const auto path = scratch() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// scratch()/name as a symbolic link to target (once).
inline void link(const std::filesystem::path& name, const std::filesystem::path& target) {
  const auto path = scratch() / name;
  std::error_code ec;
  if (std::filesystem::is_symlink(path, ec)) return;
  std::filesystem::create_directories(path.parent_path());
  std::filesystem::create_symlink(target, path);
}

// Runs f on bad input: a ConfigError (file, line, key) is the answer; any other exception is a finding. Returns
// whether f returned normally.
template <class F>
bool only_config_errors(F&& f, const char* what) {
  try {
    f();
    return true;
  } catch (const ConfigError& e) {
    check(!e.file().empty(), std::string(what) + ": a ConfigError names no file: " + e.what());
    return false;
  } catch (const std::exception& e) {
    finding(std::string(what) + ": bad input raised something other than a ConfigError: " + e.what());
  }
}

// The host's end of a serial line whose device answers with the fuzzer's bytes, whatever was asked: each read takes
// up to n of them. When they run out, a few reads time out (nothing comes) and then the line is gone
// (TransportError), so that every retry loop ends. What the host wrote is kept.
class ScriptedLine : public ByteTransport {
 public:
  explicit ScriptedLine(std::span<const std::uint8_t> replies, int timeouts_before_gone = 6)
      : replies_(replies), timeouts_left_(timeouts_before_gone) {}
  void write(std::span<const std::uint8_t> bytes) override {
    if (gone_) throw TransportError("scripted line: gone");
    written.insert(written.end(), bytes.begin(), bytes.end());
  }
  std::vector<std::uint8_t> read(size_t n, std::chrono::milliseconds) override {
    if (gone_) throw TransportError("scripted line: gone");
    const size_t take = std::min(n, replies_.size() - at_);
    std::vector<std::uint8_t> out(replies_.begin() + static_cast<std::ptrdiff_t>(at_),
                                  replies_.begin() + static_cast<std::ptrdiff_t>(at_ + take));
    at_ += take;
    if (take == 0 && --timeouts_left_ < 0) {
      gone_ = true;
      throw TransportError("scripted line: gone");
    }
    return out;
  }
  std::string describe() const override { return "scripted line"; }
  bool gone() const { return gone_; }

  std::vector<std::uint8_t> written;

 private:
  std::span<const std::uint8_t> replies_;
  size_t at_ = 0;
  int timeouts_left_;
  bool gone_ = false;
};

// A shipped rig (rigs/NAME) with its head's URDF limits: what a backend is built from.
struct ShippedRig {
  Rig rig;
  std::vector<JointCapabilities> limits;
};
inline ShippedRig shipped_rig(const std::string& name) {
  Rig rig = load_rig(data_dir() / "rigs" / name);
  auto limits = capabilities_of(read_urdf_limits(load_head(rig.head, rig.file).urdf));
  return {std::move(rig), std::move(limits)};
}

// Runs f on a backend whose line carries the fuzzer's replies: a TransportError (no answer, a bad answer, the line
// gone) is the answer to bad replies; any other exception is a finding.
template <class F>
void only_transport_errors(F&& f, const char* what) {
  try {
    f();
  } catch (const TransportError&) {
  } catch (const std::exception& e) {
    finding(std::string(what) + ": a bad reply raised something other than a TransportError: " + e.what());
  }
}

// The backend's reads after each round: finite positions and velocities, or a finding naming the protocol.
template <class Backend>
void read_finite(Backend& b, const char* protocol) {
  for (const auto& s : b.read())
    check(std::isfinite(s.position) && std::isfinite(s.velocity),
          std::string(protocol) + ": " + s.joint + " read as no number");
}

// A target with two halves, the first byte's lowest bit picking one: to_decoder or to_backend gets the rest.
template <class Decoder, class Backend>
int decoder_or_backend(const std::uint8_t* data, size_t size, Decoder to_decoder, Backend to_backend) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> rest(data + 1, size - 1);
  if (data[0] & 1)
    to_backend(rest);
  else
    to_decoder(rest);
  return 0;
}

// A file that loaded (text: what to_yaml wrote of it) loads again from scratch()/name and writes the same text.
template <class Load, class Write>
void writes_back(const std::string& text, const std::filesystem::path& name, Load load, Write to_yaml,
                 const char* what) {
  const auto back = write_input(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  try {
    check(to_yaml(load(back)) == text, std::string("a loaded ") + what + " does not write back to itself:\n" + text);
  } catch (const std::exception& e) {
    finding(std::string("a loaded ") + what + ", written back, does not load: " + e.what() + "\n" + text);
  }
}

// Splits data into chunks whose sizes the first bytes choose (1..16): how a byte stream arrives in reads.
inline std::vector<std::span<const std::uint8_t>> chunks(std::span<const std::uint8_t> data) {
  std::vector<std::span<const std::uint8_t>> out;
  if (data.empty()) return out;
  const std::uint8_t sizes = data[0];
  data = data.subspan(1);
  for (int i = 0; !data.empty(); ++i) {
    const size_t n = std::min<size_t>(data.size(), 1 + ((sizes >> (i % 8)) & 0x0F));
    out.push_back(data.first(n));
    data = data.subspan(n);
  }
  return out;
}

}  // namespace gazelab::fuzz
