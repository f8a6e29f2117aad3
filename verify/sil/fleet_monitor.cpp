#include "verify/sil/fleet_monitor.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "daemon/truth_channel.h"

namespace flotilla::verify {

Status FleetMonitor::add_truth_pipe(const std::string& id, UniqueFd pipe) {
  const int flags = ::fcntl(pipe.get(), F_GETFL);
  if (flags < 0 || ::fcntl(pipe.get(), F_SETFL, flags | O_NONBLOCK) != 0)
    return Status::error("truth pipe of " + id + ": fcntl: " + std::strerror(errno));
  truth_pipes_.push_back(TruthPipe{id, std::move(pipe), {}});
  return Status();
}

void FleetMonitor::receive() {
  std::vector<daemon::TruthRecord> records;
  for (TruthPipe& p : truth_pipes_) {
    if (!p.fd) continue;
    char buf[4096];
    for (;;) {
      const ssize_t n = ::read(p.fd.get(), buf, sizeof(buf));
      if (n > 0) {
        p.pending.append(buf, static_cast<size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n == 0) p.fd.reset();  // every writer has exited: nothing more can come
      break;                     // EAGAIN: nothing waiting now
    }
    records.clear();
    daemon::take_truth_records(p.pending, records);
    if (records.empty()) continue;
    std::lock_guard<std::mutex> guard(mutex_);
    std::vector<TruthSample>& track = truth_[p.id];
    double& latest = latest_s_.try_emplace(p.id, records.front().t_s).first->second;
    for (const daemon::TruthRecord& r : records) {
      track.push_back(TruthSample{r.t_s, r.x_m, r.y_m, r.heading_rad});
      latest = std::max(latest, r.t_s);
    }
  }
}

double FleetMonitor::min_time_s(const std::vector<std::string>& ids) const {
  std::lock_guard<std::mutex> guard(mutex_);
  double least = -1;
  for (size_t i = 0; i < ids.size(); ++i) {
    auto it = latest_s_.find(ids[i]);
    if (it == latest_s_.end()) return -1;
    least = i == 0 ? it->second : std::min(least, it->second);
  }
  return least;
}

std::map<std::string, std::vector<TruthSample>> FleetMonitor::truth() const {
  std::lock_guard<std::mutex> guard(mutex_);
  return truth_;
}

}  // namespace flotilla::verify
