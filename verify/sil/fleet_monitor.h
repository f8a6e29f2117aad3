// The verification monitor: every vehicle's truth samples {t, x, y, heading}, read from the vehicle's own
// truth pipe (sil.truth_fd, daemon/truth_channel.h). Truth is not in the knowledge base, so no vehicle can
// read another's; and the monitor needs no gossip: a vehicle writes a sample at each of its gossip sends, so
// the latest sample's time is that vehicle's clock as DEMETER's probes saw it (what paces the launcher).
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "kb/status.h"
#include "kb/unique_fd.h"

namespace flotilla::verify {

/// One true pose sample of a vehicle, in its virtual time.
struct TruthSample {
  double t_s = 0, x_m = 0, y_m = 0, heading_rad = 0;
};

/// Has no thread of its own: the owner calls receive() now and then. A pipe that fills up makes its writer
/// wait (no sample is dropped); the launcher's lockstep lead keeps the fleet from getting that far ahead.
class FleetMonitor {
 public:
  /// Reads vehicle `id`'s truth records from `pipe`, the read end of its sil.truth_fd (made non-blocking
  /// here).
  [[nodiscard]] Status add_truth_pipe(const std::string& id, UniqueFd pipe);

  /// Reads every truth record waiting in the pipes, without blocking. One thread at a time.
  void receive();

  /// The smallest over `ids` of each vehicle's latest sample time, or -1 if one has sent none yet.
  double min_time_s(const std::vector<std::string>& ids) const;

  /// Every truth sample received so far, per agent id, in the order each vehicle wrote them (scoring orders
  /// them by time and drops repeats).
  std::map<std::string, std::vector<TruthSample>> truth() const;

 private:
  struct TruthPipe {
    std::string id;
    UniqueFd fd;
    std::string pending;  // bytes of a record not read whole yet
  };
  std::vector<TruthPipe> truth_pipes_;
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<TruthSample>> truth_;
  std::map<std::string, double> latest_s_;  // per id: the latest sample time, its clock
};

}  // namespace flotilla::verify
