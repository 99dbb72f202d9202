#pragma once
// Byte transports under the protocol code: a real serial port (libserialport) in use, a pseudo-terminal in tests.
// Protocol code sees only this interface, never a file descriptor.

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace gazelab {

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteTransport {
 public:
  virtual ~ByteTransport() = default;
  // Writes every byte or throws TransportError (a closed or failed line).
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  // Reads exactly n bytes, or fewer when timeout passes first (0: what has come in by now, without waiting); throws
  // TransportError when the line is gone.
  virtual std::vector<std::uint8_t> read(size_t n, std::chrono::milliseconds timeout) = 0;
  virtual std::string describe() const = 0;
};

// A serial port through libserialport: 8N1, no flow control, at baud. Throws TransportError naming the port.
std::unique_ptr<ByteTransport> open_serial_port(const std::string& port, int baud);

// One end of a pseudo-terminal, in raw mode (libserialport cannot open ptys: it looks devices up under
// /sys/class/tty and calls TIOCMGET, which ptys refuse).
class PtyTransport : public ByteTransport {
 public:
  explicit PtyTransport(int fd, std::string name);  // takes ownership of fd
  ~PtyTransport() override;
  void write(std::span<const std::uint8_t> bytes) override;
  std::vector<std::uint8_t> read(size_t n, std::chrono::milliseconds timeout) override;
  std::string describe() const override { return name_; }
  void close();
  long bytes_written() const { return written_; }

 private:
  int fd_;
  std::string name_;
  long written_ = 0;
};

// A connected pseudo-terminal pair: the device (emulator) side and the host side a backend talks through.
struct PtyPair {
  std::unique_ptr<PtyTransport> device;
  std::unique_ptr<PtyTransport> host;
  std::string host_name;  // /dev/pts/N
  static PtyPair open();
};

}  // namespace gazelab
