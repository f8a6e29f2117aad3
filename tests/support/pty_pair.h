// PtyPair: a real pseudo-terminal pair whose master side a test plays as a device (a GPS receiver, a boat's
// e-board) while the code under test opens the slave tty like a serial port.
#pragma once

#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <cstddef>
#include <string>

namespace flotilla::testing {

class PtyPair {
 public:
  PtyPair() {
    char name[128] = {};
    if (::openpty(&master_, &slave_, name, nullptr, nullptr) == 0) slave_path_ = name;
  }
  ~PtyPair() { unplug(); }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;

  bool ok() const { return master_ >= 0 && !slave_path_.empty(); }
  /// The tty the code under test opens.
  const std::string& slave_path() const { return slave_path_; }

  /// Writes bytes as the device would send them.
  bool write_bytes(const void* data, size_t size) {
    return ::write(master_, data, size) == static_cast<ssize_t>(size);
  }

  /// Everything the host wrote within `timeout_ms`.
  std::string read_all(int timeout_ms) {
    std::string out;
    pollfd p{master_, POLLIN, 0};
    while (::poll(&p, 1, out.empty() ? timeout_ms : 20) > 0 && (p.revents & POLLIN)) {
      char buf[256];
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) break;
      out.append(buf, static_cast<size_t>(n));
    }
    return out;
  }

  /// Waits at most `timeout_ms` until sent bytes are readable on the host's side (a pty delivers them
  /// asynchronously); true if they are. The host opened the tty raw, so any of its descriptors tells.
  bool delivered(int timeout_ms) const {
    pollfd p{slave_, POLLIN, 0};
    return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN);
  }

  /// Closes both ends, as pulling the USB cable does.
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

}  // namespace flotilla::testing
