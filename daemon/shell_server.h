// The UDP shell: one text request per datagram, one reply datagram (docs/SHELL.md).
//
// It runs on its own thread and touches only the thread-safe KnowledgeBase and the ShellHooks, never the
// daemon loop, so a flood costs at most a token bucket's worth of requests per second and cannot stall it;
// each source address has a bucket of its own too, so one flooding host cannot starve the other clients.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "daemon/request_mac.h"
#include "daemon/shell_config.h"
#include "daemon/shell_rate_limit.h"
#include "daemon/shell_source_limit.h"
#include "kb/knowledge_base.h"
#include "kb/status.h"
#include "kb/unique_fd.h"

namespace flotilla::daemon {

class ShellServer {
 public:
  /// Validates `cfg`, loads its key file, and binds the UDP socket (so bound_port() is known at once).
  /// Fails, naming the key and the reason, on a non-numeric bind_host, a rate <= 0, a bad key file or a
  /// failed bind; `out` is untouched then. `kb` must outlive the server.
  [[nodiscard]] static Status create(kb::KnowledgeBase& kb, const ShellConfig& cfg, ShellHooks hooks,
                                     std::unique_ptr<ShellServer>& out);
  ~ShellServer();  ///< stop()s
  ShellServer(const ShellServer&) = delete;
  ShellServer& operator=(const ShellServer&) = delete;

  /// Starts the shell thread (poll on the socket and a wake-up eventfd). Fails if already started.
  [[nodiscard]] Status start();
  /// Wakes and joins the shell thread; idempotent; the socket stays bound until destruction.
  void stop();
  /// The bound UDP port (the ephemeral one when cfg.port was 0).
  uint16_t bound_port() const { return port_; }
  /// Turns `set` and `algorithm` on or off from the next request on (shell.allow_set changed by SIGHUP).
  /// Thread-safe. @see ShellConfig::allow_set
  void set_allow_set(bool allow) { allow_set_.store(allow, std::memory_order_relaxed); }

  /// Executes one request text (a trailing newline is ignored) and returns the reply text. `from_loopback`:
  /// the sender is 127.0.0.0/8; `authenticated`: the caller already checked a MAC (a "mac ..." request is
  /// verified here either way). Thread-safe (serialised); used by the shell thread and by tests.
  std::string execute(std::string_view request, bool from_loopback, bool authenticated);

  /// What the shell has seen since create(). `errors` counts every ERR reply, including the
  /// `rejected_unauthenticated` ones; dropped datagrams get no reply and are not requests.
  struct Counters {
    uint64_t requests, errors, dropped_rate_limited, dropped_oversized, rejected_unauthenticated;
  };
  Counters counters() const;

 private:
  ShellServer(kb::KnowledgeBase& kb, const ShellConfig& cfg, ShellHooks hooks);
  void run();
  void handle_datagram(std::string_view data, size_t real_size, const void* from, unsigned from_len);
  std::string execute_locked(std::string_view request, bool from_loopback, bool authenticated);
  std::string counter_lines() const;

  kb::KnowledgeBase& kb_;
  const ShellConfig cfg_;
  const ShellHooks hooks_;
  UniqueFd socket_;
  UniqueFd wake_;
  uint16_t port_ = 0;
  std::thread thread_;
  std::atomic<bool> allow_set_;  // starts as cfg_.allow_set; set_allow_set() changes it

  std::mutex execute_mutex_;
  std::optional<RequestVerifier> verifier_;  // set iff cfg_.key_file is; guarded by execute_mutex_
  SourceRateLimit per_source_;               // shell thread only
  TokenBucket bucket_;                       // shell thread only: all sources together

  std::atomic<uint64_t> requests_{0};
  std::atomic<uint64_t> errors_{0};
  std::atomic<uint64_t> dropped_rate_limited_{0};
  std::atomic<uint64_t> dropped_oversized_{0};
  std::atomic<uint64_t> rejected_unauthenticated_{0};
};

}  // namespace flotilla::daemon
