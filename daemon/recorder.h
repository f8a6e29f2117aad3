// SIL recording: one vehicle's true and estimated pose at every tick, and every knowledge delta it sent and
// applied, as CSV files in record.dir (merged per mission by `flotilla sil`).
#pragma once

#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "hal/platform.h"
#include "kb/gossip_transport.h"
#include "kb/record.h"
#include "kb/status.h"

namespace flotilla::daemon {

class Recorder {
 public:
  /// Creates `dir` if needed and opens dir/poses.csv and dir/deltas.csv (truncated).
  [[nodiscard]] static Status open(const std::string& dir, std::unique_ptr<Recorder>& out);
  ~Recorder();

  /// One row of poses.csv: t_s,true_x_m,true_y_m,true_heading_rad,est_x_m,est_y_m,est_heading_rad,speed_mps
  /// (true_* empty when the platform has no truth). Loop thread only.
  void pose(double t_s, const std::optional<hal::Pose>& truth, const hal::Pose& estimate);

  /// One row of deltas.csv: t_s,direction(sent|applied|stale),key,clock,writer,value (`<deleted>` for a
  /// tombstone). Any thread.
  void delta(double t_s, kb::GossipTransport::RecordEvent event, const kb::Record& record);

  /// Flushes both files.
  void flush();

 private:
  Recorder() = default;
  std::FILE* poses_ = nullptr;
  std::FILE* deltas_ = nullptr;
  std::mutex deltas_mutex_;
};

}  // namespace flotilla::daemon
