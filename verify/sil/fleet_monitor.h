// The verification monitor: a knowledge base of its own that subscribes to the fleet's gossip (as DEMETER's
// probes did: the vehicles' clocks, which pace the launcher) and every vehicle's truth samples
// {t, x, y, heading}, read from the vehicle's own truth pipe (sil.truth_fd, daemon/truth_channel.h): truth
// is not in the knowledge base, so no vehicle can read another's.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "kb/gossip_transport.h"
#include "kb/knowledge_base.h"
#include "kb/unique_fd.h"

namespace flotilla::verify {

/// One true pose sample of a vehicle, in its virtual time.
struct TruthSample {
  double t_s = 0, x_m = 0, y_m = 0, heading_rad = 0;
};

/// Has no thread of its own: the owner calls receive() often enough for the socket's receive buffer (4 MB,
/// thousands of datagrams) to hold what arrives in between; kernel_drops() says if it did not.
class FleetMonitor {
 public:
  /// Listens on 127.0.0.1:`port` (0 = any) for gossip of `domain`. Sends nothing (it has no peers).
  [[nodiscard]] static Status create(const std::string& domain, uint16_t port,
                                     std::unique_ptr<FleetMonitor>& out);
  ~FleetMonitor();
  [[nodiscard]] Status start();
  void stop();
  uint16_t port() const;

  /// Reads vehicle `id`'s truth records from `pipe`, the read end of its sil.truth_fd (made non-blocking
  /// here). Call before start().
  [[nodiscard]] Status add_truth_pipe(const std::string& id, UniqueFd pipe);

  /// Applies every datagram waiting on the socket (clocks) and reads every truth record waiting in the
  /// pipes, without blocking. Returns how many datagrams were read. One thread at a time.
  size_t receive();

  /// Datagrams the kernel dropped because the monitor did not read in time (its view of the clocks lagged;
  /// truth is not affected).
  uint64_t kernel_drops() const;

  /// The smallest agent.{id}.time over `ids`, or -1 if one has not been heard of yet.
  double min_time_s(const std::vector<std::string>& ids) const;

  /// Every truth sample received so far, per agent id, in the order each vehicle wrote them (scoring orders
  /// them by time and drops repeats).
  std::map<std::string, std::vector<TruthSample>> truth() const;

 private:
  FleetMonitor() = default;
  std::unique_ptr<kb::KnowledgeBase> kb_;
  std::unique_ptr<kb::GossipTransport> transport_;
  struct TruthPipe {
    std::string id;
    UniqueFd fd;
    std::string pending;  // bytes of a record not read whole yet
  };
  std::vector<TruthPipe> truth_pipes_;
  void read_truth_pipes();
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<TruthSample>> truth_;
};

}  // namespace flotilla::verify
