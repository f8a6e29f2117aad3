// flotillad: one vehicle's daemon. Owns the knowledge base, the platform, the gossip transport, the UDP shell
// and the running algorithm, and drives them from one fixed-rate MAPE-K loop.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "algorithms/algorithm.h"
#include "daemon/algorithm_selector.h"
#include "daemon/comm_failsafe.h"
#include "daemon/config.h"
#include "daemon/lockstep_gate.h"
#include "daemon/loop_timer.h"
#include "daemon/recorder.h"
#include "daemon/shell_server.h"
#include "daemon/systemd_notify.h"
#include "daemon/truth_channel.h"
#include "hal/platform.h"
#include "kb/gossip_transport.h"
#include "kb/knowledge_base.h"

namespace flotilla::daemon {

/// Set by the signal handlers, read by the loop (async-signal-safe).
struct SignalFlags {
  std::atomic<bool> stop{false};
  std::atomic<bool> reload{false};
};

class Daemon {
 public:
  /// Builds every component from `config`. On SIGHUP `config_path` (may be empty) is re-read and the command
  /// line `overrides` ("key=value") applied again on top. Fails with a message naming the component and
  /// reason.
  [[nodiscard]] static Status create(Config config, std::string config_path,
                                     std::vector<std::string> overrides, SignalFlags& flags,
                                     std::unique_ptr<Daemon>& out);
  ~Daemon();

  /// Runs the loop until a stop signal, then stops the platform, saves the snapshot, returns the exit code.
  int run();

 private:
  Daemon(Config config, std::string config_path, std::vector<std::string> overrides, SignalFlags& flags);
  Status init();
  void tick();
  void send_knowledge(double now_s);
  void publish_platform_state();
  bool comm_failsafe_engaged(double now_s);
  void reload();
  void save_snapshot_now();
  void publish_figures();
  std::string stats_text() const;
  std::string owned_key_reason(std::string_view key) const;  // the shell's ShellHooks::owned_key
  Status switch_algorithm_request(const std::string& name,
                                  const std::vector<std::pair<std::string, std::string>>& args);

  Config config_;
  std::string config_path_;
  std::vector<std::string> overrides_;
  SignalFlags& flags_;
  std::string agent_id_;
  std::string snapshot_path_;

  std::unique_ptr<kb::KnowledgeBase> kb_;
  std::unique_ptr<hal::Platform> platform_;
  std::unique_ptr<kb::GossipTransport> transport_;
  std::unique_ptr<ShellServer> shell_;
  std::unique_ptr<AlgorithmSelector> selector_;
  std::unique_ptr<Recorder> recorder_;
  std::unique_ptr<TruthChannel> truth_channel_;  // sil.truth_fd
  std::optional<TruthRecord> last_truth_;        // the true pose of the last tick (SIL platforms only)
  LoopTimer timer_;
  std::optional<LockstepGate> lockstep_;  // loop.lockstep_fd
  SystemdNotifier notifier_;
  CommFailsafe comm_failsafe_;  // failsafe.comm_timeout_s

  double send_period_s_ = 0.2;
  double next_send_s_ = 0;
  double snapshot_period_s_ = 0;
  double next_snapshot_s_ = 0;
  double next_watchdog_s_ = 0;  // wall clock seconds (the watchdog is wall time)
  double next_status_s_ = 0;
  uint64_t stall_at_tick_ = 0;

  kb::KnowledgeBase::Handle location_, heading_, speed_, battery_, status_, time_;
  std::atomic<double> record_time_s_{0};          // loop clock for rows written from the receive thread
  std::atomic<uint64_t> lockstep_incomplete_{0};  // ticks whose delivery timed out (loop.lockstep_incomplete)

  // What `stats` (the shell thread) shows of the loop thread's own state. The loop publishes a copy after
  // each tick and reload, so the shell never reads config_, the timer's clock or the failsafe while the loop
  // replaces them.
  struct LoopFigures {
    double hz = 0;
    double time_s = 0;
    bool comm_engaged = false;
    uint64_t comm_trips = 0;
  };
  mutable std::mutex figures_mutex_;
  LoopFigures figures_;  // guarded by figures_mutex_
};

}  // namespace flotilla::daemon
