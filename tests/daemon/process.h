// Test helpers: run a real flotillad process, talk UDP to it.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace flotilla::testing {

/// A child process (killed on destruction, and when the test runner dies: PR_SET_PDEATHSIG).
class Process {
 public:
  /// Starts `argv[0]` with `argv`, stderr and stdout to `log_path`, extra `env` entries ("K=V").
  Process(const std::vector<std::string>& argv, const std::string& log_path,
          const std::vector<std::string>& env = {});
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const;
  /// Waits up to `timeout_ms` for exit; returns the exit code (128+signal if killed), or nullopt on timeout.
  std::optional<int> wait(int timeout_ms);
  /// The log so far.
  std::string log() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string log_path_;
};

/// A UDP port free on 127.0.0.1 right now (bound then released), and not handed out by this function to
/// any process in the last two minutes (/tmp/flotilla-test-ports).
uint16_t free_udp_port();

/// Sends `request` to 127.0.0.1:`port` and returns the reply, or nullopt after `timeout_ms`.
std::optional<std::string> udp_request(uint16_t port, const std::string& request, int timeout_ms = 1000);

}  // namespace flotilla::testing
