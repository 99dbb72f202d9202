#include "gazelab/hw/byte_transport.hpp"

#include <fcntl.h>
#include <libserialport.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gazelab {
namespace {

class SerialPortTransport : public ByteTransport {
 public:
  SerialPortTransport(const std::string& name, int baud) : name_(name) {
    if (sp_get_port_by_name(name.c_str(), &port_) != SP_OK) throw TransportError(name + ": no such serial port");
    auto check = [&](sp_return r, const char* what) {
      if (r != SP_OK) {
        char* msg = sp_last_error_message();
        const std::string text = name + ": " + what + ": " + (msg ? msg : "failed");
        if (msg) sp_free_error_message(msg);
        throw TransportError(text);
      }
    };
    check(sp_open(port_, SP_MODE_READ_WRITE), "cannot open");
    check(sp_set_baudrate(port_, baud), "cannot set the baud rate");
    check(sp_set_bits(port_, 8), "cannot set 8 data bits");
    check(sp_set_parity(port_, SP_PARITY_NONE), "cannot set no parity");
    check(sp_set_stopbits(port_, 1), "cannot set 1 stop bit");
    check(sp_set_flowcontrol(port_, SP_FLOWCONTROL_NONE), "cannot turn flow control off");
  }
  ~SerialPortTransport() override {
    if (port_) {
      sp_close(port_);
      sp_free_port(port_);
    }
  }
  void write(std::span<const std::uint8_t> bytes) override {
    const int n = sp_blocking_write(port_, bytes.data(), bytes.size(), 1000);
    if (n < 0 || static_cast<size_t>(n) != bytes.size()) throw TransportError(name_ + ": write failed");
  }
  std::vector<std::uint8_t> read(size_t n, std::chrono::milliseconds timeout) override {
    std::vector<std::uint8_t> out(n);
    // (libserialport's blocking read waits for ever on a timeout of 0: a 0 here is "what has come in by now")
    const int got = timeout.count() > 0 ? sp_blocking_read(port_, out.data(), n, static_cast<unsigned>(timeout.count()))
                                        : sp_nonblocking_read(port_, out.data(), n);
    if (got < 0) throw TransportError(name_ + ": read failed");
    out.resize(static_cast<size_t>(got));
    return out;
  }
  std::string describe() const override { return name_; }

 private:
  std::string name_;
  sp_port* port_ = nullptr;
};

}  // namespace

std::unique_ptr<ByteTransport> open_serial_port(const std::string& port, int baud) {
  return std::make_unique<SerialPortTransport>(port, baud);
}

PtyTransport::PtyTransport(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}

PtyTransport::~PtyTransport() { close(); }

void PtyTransport::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void PtyTransport::write(std::span<const std::uint8_t> bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    if (fd_ < 0) throw TransportError(name_ + ": closed");
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw TransportError(name_ + ": write failed: " + std::strerror(errno));
    }
    done += static_cast<size_t>(n);
    written_ += n;
  }
}

std::vector<std::uint8_t> PtyTransport::read(size_t n, std::chrono::milliseconds timeout) {
  std::vector<std::uint8_t> out;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (out.size() < n) {
    if (fd_ < 0) throw TransportError(name_ + ": closed");
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() < 0) break;
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw TransportError(name_ + ": poll failed: " + std::strerror(errno));
    if (r == 0) break;
    if (p.revents & (POLLHUP | POLLERR) && !(p.revents & POLLIN))
      throw TransportError(name_ + ": the other end closed");
    std::uint8_t buf[256];
    const ssize_t got = ::read(fd_, buf, std::min(sizeof buf, n - out.size()));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) throw TransportError(name_ + ": the other end closed");
    out.insert(out.end(), buf, buf + got);
  }
  return out;
}

PtyPair PtyPair::open() {
  int master = -1, slave = -1;
  char name[256] = "";
  if (openpty(&master, &slave, name, nullptr, nullptr) != 0)
    throw TransportError(std::string("openpty failed: ") + std::strerror(errno));
  // Raw mode on both ends: cooked mode eats 0x7F and 0x03, echoes, maps 0x0A to 0D 0A and treats 0x13 as XOFF.
  for (int fd : {master, slave}) {
    termios t{};
    tcgetattr(fd, &t);
    cfmakeraw(&t);
    tcsetattr(fd, TCSANOW, &t);
  }
  PtyPair p;
  p.device = std::make_unique<PtyTransport>(master, std::string("pty master of ") + name);
  p.host = std::make_unique<PtyTransport>(slave, name);
  p.host_name = name;
  return p;
}

}  // namespace gazelab
