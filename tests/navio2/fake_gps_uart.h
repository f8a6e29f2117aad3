// FakeGpsUart: the test side of a real pseudo-terminal pair, playing a u-blox receiver on a UART.
#pragma once

#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

namespace flotilla::hal::navio2::testing {

class FakeGpsUart {
 public:
  FakeGpsUart() {
    char name[128] = {};
    if (::openpty(&master_, &slave_, name, nullptr, nullptr) == 0) slave_path_ = name;
  }
  ~FakeGpsUart() { unplug(); }
  FakeGpsUart(const FakeGpsUart&) = delete;
  FakeGpsUart& operator=(const FakeGpsUart&) = delete;

  bool ok() const { return master_ >= 0 && !slave_path_.empty(); }
  /// The tty the host opens (navio2.gps_uart).
  const std::string& tty() const { return slave_path_; }

  /// Writes bytes as the receiver would send them.
  bool send(const std::vector<uint8_t>& bytes) {
    return ::write(master_, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
  }

  /// Everything the host wrote within `timeout_ms`.
  std::vector<uint8_t> receive(int timeout_ms) {
    std::vector<uint8_t> out;
    pollfd p{master_, POLLIN, 0};
    while (::poll(&p, 1, out.empty() ? timeout_ms : 20) > 0 && (p.revents & POLLIN)) {
      uint8_t buf[256];
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) break;
      out.insert(out.end(), buf, buf + n);
    }
    return out;
  }

  /// Waits at most `timeout_ms` until sent bytes are readable on the host's side (a pty delivers them
  /// asynchronously); true if they are. The host opened the tty raw, so any of its descriptors tells.
  bool delivered(int timeout_ms) const {
    pollfd p{slave_, POLLIN, 0};
    return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN);
  }

  /// Closes both ends, as pulling a USB receiver does.
  void unplug() {
    if (master_ >= 0) ::close(master_);
    if (slave_ >= 0) ::close(slave_);
    master_ = slave_ = -1;
  }

 private:
  int master_ = -1;
  int slave_ = -1;  // held so the pty stays alive before the host opens it
  std::string slave_path_;
};

}  // namespace flotilla::hal::navio2::testing
