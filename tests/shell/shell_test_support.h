// Helpers for the shell tests: a temporary directory, reply lines, key files, and a UDP peer on loopback.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "daemon/request_mac.h"
#include "kb/unique_fd.h"
#include "tests/support/scoped_temp_dir.h"

namespace flotilla::daemon::testing {

/// A fresh folder /tmp/flotilla-shell-XXXXXX, removed with its files on destruction.
class TempDir : public flotilla::testing::ScopedTempDir {
 public:
  TempDir() : ScopedTempDir("shell") {}
};

/// The lines of `text`, without their '\n' (a last line without one counts too).
std::vector<std::string> lines_of(const std::string& text);

/// A fixed test key (bytes 1..32).
RequestKey test_key();

/// Writes `key` to `path` with file mode `mode`; returns `path`.
std::string write_key_file(const std::string& path, const RequestKey& key, unsigned mode = 0600);

/// A UDP socket connected to 127.0.0.1:`port`.
class UdpPeer {
 public:
  explicit UdpPeer(uint16_t port);
  /// Sends one datagram.
  void send(std::string_view data);
  /// The next datagram, or nullopt if none arrives within `timeout_ms` (a bound for a lost reply, not a
  /// timing assertion).
  std::optional<std::string> receive(int timeout_ms = 5000);
  /// send() then receive().
  std::optional<std::string> ask(std::string_view request, int timeout_ms = 5000);

 private:
  UniqueFd fd_;
};

}  // namespace flotilla::daemon::testing
