// SIL ground truth on its own channel. A simulated vehicle's true pose goes to the launcher's monitor over an
// inherited pipe (sil.truth_fd), never into the knowledge base: no algorithm can read another vehicle's
// truth (a real fleet has none), and truth costs no gossip. The daemon writes one record per gossip send,
// the instants at which the monitor sampled truth when it travelled as agent.ID.truth.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "kb/status.h"
#include "kb/unique_fd.h"

namespace flotilla::daemon {

/// One true pose sample, in the vehicle's virtual time; the pipe carries it as these 32 bytes (both ends
/// run on the same machine, so host byte order is the format).
struct TruthRecord {
  double t_s = 0, x_m = 0, y_m = 0, heading_rad = 0;
};
static_assert(sizeof(TruthRecord) == 32, "the pipe format is four doubles");

/// The writing end, in flotillad.
class TruthChannel {
 public:
  /// Takes `fd` (inherited from the launcher); fails naming sil.truth_fd unless it is an open pipe or FIFO.
  [[nodiscard]] static Status open(int fd, std::unique_ptr<TruthChannel>& out);

  /// Writes one record whole (32 bytes are below PIPE_BUF, so a record is never torn; the write blocks while
  /// the pipe is full, so no sample is dropped). False on the one write that finds the reader gone; every
  /// later write does nothing and returns true (the caller warns once).
  bool write(const TruthRecord& record);

 private:
  explicit TruthChannel(int fd) : fd_(fd) {}
  UniqueFd fd_;
  bool broken_ = false;
};

/// The reading end's decoder: moves the whole records at the front of `bytes` into `out` and leaves a
/// partial one in `bytes`.
void take_truth_records(std::string& bytes, std::vector<TruthRecord>& out);

}  // namespace flotilla::daemon
