// flotctl's side of the shell protocol: send one request datagram, wait for its one reply datagram.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "kb/status.h"
#include "kb/unique_fd.h"

namespace flotilla::daemon {

/// A UDP socket connected to one shell (so only that address's datagrams are read).
class ShellClient {
 public:
  ShellClient() = default;

  /// Opens a socket to `host` : `port`; `host` is a numeric IPv4 address or a name that resolves to one
  /// (getaddrinfo; static builds take numeric addresses only). Fails with one line naming the host that does
  /// not resolve, or the socket error; `out` is untouched then.
  [[nodiscard]] static Status connect(const std::string& host, uint16_t port, ShellClient& out);

  /// Sends `request` and waits up to `timeout_ms` for the reply, which goes to `reply` as received. Fails
  /// ("no answer from 127.0.0.1:41000 within 1000 ms", or the socket error) when none arrives; late replies
  /// to earlier requests are discarded first.
  [[nodiscard]] Status request(std::string_view request, int timeout_ms, std::string& reply);

 private:
  UniqueFd socket_;
  std::string where_;  // "host:port" for messages
};

}  // namespace flotilla::daemon
