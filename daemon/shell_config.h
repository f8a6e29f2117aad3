// What the UDP shell is configured with, and what it asks of the daemon. Protocol: docs/SHELL.md.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kb/status.h"

namespace flotilla::daemon {

/// Default UDP port of the shell (the daemon's shell.port, flotctl's -p).
inline constexpr uint16_t kDefaultShellPort = 41000;

/// The shell's settings (the daemon fills them from its shell.* config keys).
struct ShellConfig {
  std::string bind_host = "127.0.0.1";  ///< numeric IPv4 address to bind ("0.0.0.0" for every interface)
  uint16_t port = 0;                    ///< UDP port; 0 = an ephemeral port (see ShellServer::bound_port)
  bool allow_set = false;               ///< whether `set` and `algorithm` are allowed at all
  std::string key_file;                 ///< request key (kb/key_file.h rules); empty = no MAC needed
  double max_requests_per_s = 500;      ///< token-bucket rate (burst: one second's worth); excess dropped
  /// The same, for each source address (taken first, so a flooder's dropped datagrams cost the others
  /// nothing); at most the global rate makes sense.
  double max_requests_per_source_per_s = 100;
};

/// Named arguments of an algorithm switch, in request order ("k=v" -> {"k", "v"}).
using AlgorithmArgs = std::vector<std::pair<std::string, std::string>>;

/// What the shell asks of the daemon (filled in by the daemon; every callback is called on the shell
/// thread, never on the loop thread). An empty function means "not available here".
struct ShellHooks {
  /// `key=value` lines (loop, transport counters), each ending in '\n'; the shell appends its shell.* lines.
  std::function<std::string()> stats;
  /// Switches this agent's algorithm to `name` with `args`; an error (kept algorithm) names the reason.
  std::function<Status(const std::string& name, const AlgorithmArgs& args)> switch_algorithm;
  /// Why `set` and `del` may not write `key` (the daemon writes it itself, so a shell write would be
  /// overwritten at once), or empty if it may. Empty function: every key may be written.
  std::function<std::string(std::string_view key)> owned_key;
};

}  // namespace flotilla::daemon
