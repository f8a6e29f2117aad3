// flotctl, the shell client (modelled on redis-cli): options, one-shot requests and the request prompt.
//
//   flotctl [-h HOST] [-p PORT] [--key FILE] [--timeout-ms N] [COMMAND...]
//
// Options are getopt_long style ("-p 41000", "-p41000", "--port 41000", "--port=41000") and end at the first
// word that is not one, or at "--": `flotctl -p 41001 set a.b -3` sends "set a.b -3". As in redis-cli, -h is
// the host and help is --help (or -?). HOST is a numeric IPv4 address or a name that resolves to one.
//
// Exit codes: 0 a reply (or the interactive prompt ended), 1 an ERR reply, 2 no answer within the timeout or
// a usage error. Requests read from a pipe or a file (batch mode: stdin not a terminal, no COMMAND) all run,
// and the exit code is the worst of theirs: 2 if any got no answer, else 1 if any got an ERR reply. At the
// interactive prompt replies never change the exit code. `list` pages are followed automatically. Details:
// docs/SHELL.md, "flotctl".
#pragma once

#include <iosfwd>
#include <span>
#include <string>

namespace flotilla::daemon {

/// Exit codes of flotctl.
inline constexpr int kFlotctlOk = 0;
inline constexpr int kFlotctlErrReply = 1;
inline constexpr int kFlotctlNoAnswerOrUsage = 2;

/// The prompt flotctl shows before each request line at a terminal.
inline constexpr char kFlotctlPrompt[] = "flotilla> ";

/// Where flotctl's request lines come from when there is no COMMAND: a stream (a pipe, a file, the plain
/// prompt, the tests) or a line editor at a terminal (flotctl.cpp, with libedit).
class FlotctlLineSource {
 public:
  virtual ~FlotctlLineSource() = default;
  /// Reads the next line, without its newline, into `line` (showing the prompt if there is one); returns
  /// false at the end of input.
  [[nodiscard]] virtual bool read(std::string& line) = 0;
  /// Called with each request as it is sent (`!!` already expanded), for a line editor's history.
  virtual void remember(const std::string& request) { (void)request; }
  /// True when a person types the lines at a prompt; false in batch mode, where replies set the exit code.
  [[nodiscard]] virtual bool interactive() const = 0;
};

/// The `--help` text (options, exit codes, and the command table's usage lines).
std::string flotctl_usage();

/// Runs flotctl with `args` (argv without argv[0]): replies to `out`, diagnostics to `err`; with no COMMAND
/// reads request lines from `lines`. Returns the exit code (see the top of this file).
int run_flotctl(std::span<const std::string> args, FlotctlLineSource& lines, std::ostream& out,
                std::ostream& err);

/// As above, with request lines from `in`: interactive (printing kFlotctlPrompt) when `prompt`, else batch.
int run_flotctl(std::span<const std::string> args, std::istream& in, std::ostream& out, std::ostream& err,
                bool prompt);

}  // namespace flotilla::daemon
