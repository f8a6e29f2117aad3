// flotctl's command-line options, getopt_long style, from one table that also writes their --help lines.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "daemon/shell_config.h"

namespace flotilla::daemon {

/// Default reply timeout of flotctl, in milliseconds.
inline constexpr int kFlotctlDefaultTimeoutMs = 1000;
/// Longest reply timeout flotctl takes, in milliseconds.
inline constexpr int kFlotctlMaxTimeoutMs = 600'000;

/// What flotctl's command line asks for.
struct FlotctlOptions {
  std::string host = "127.0.0.1";  ///< numeric IPv4 address or a host name
  uint16_t port = kDefaultShellPort;
  std::string key_file;  ///< empty: requests are not signed
  int timeout_ms = kFlotctlDefaultTimeoutMs;
  std::string command;  ///< the words after the options, joined by spaces; empty: requests from stdin
  bool help = false;
  bool version = false;
};

/// Fills `out` from `args` (argv without argv[0]) as getopt_long would with "+" (stop at the first
/// non-option): `-p 41000`, `-p41000`, `--port 41000`, `--port=41000`; short flags without a value may be
/// clustered, the last one of a cluster may take a value (`-?`); a lone `-` and anything after `--` are
/// words. Long options are spelt out in full (no abbreviations). Returns the problem as one line naming the
/// option as typed (`unknown option --bogus`, `-p needs a value (PORT)`, `-p "abc": want a port 1..65535`),
/// or "" when the arguments are good.
[[nodiscard]] std::string parse_flotctl_options(std::span<const std::string> args, FlotctlOptions& out);

/// The options part of `flotctl --help`: one line per option, from the same table as the parser.
std::string flotctl_options_help();

}  // namespace flotilla::daemon
