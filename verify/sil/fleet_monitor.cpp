#include "verify/sil/fleet_monitor.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "daemon/truth_channel.h"

namespace flotilla::verify {

Status FleetMonitor::create(const std::string& domain, uint16_t port, std::unique_ptr<FleetMonitor>& out) {
  std::unique_ptr<FleetMonitor> m(new FleetMonitor());
  m->kb_ = std::make_unique<kb::KnowledgeBase>(kb::writer_id_for("monitor"));
  kb::TransportConfig tc;
  tc.agent_id = "monitor";
  tc.domain = domain;
  tc.bind_host = "127.0.0.1";
  tc.port = port;
  tc.warn_unauthenticated = false;  // a loopback-only listener of the launcher's own fleet
  tc.receive_thread = false;        // receive() from the launcher's thread: no wake-up per datagram
  if (Status s = kb::GossipTransport::create(*m->kb_, tc, m->transport_); !s.ok()) return s;
  out = std::move(m);
  return Status();
}

FleetMonitor::~FleetMonitor() {
  stop();
}

Status FleetMonitor::start() {
  return transport_->start();
}

void FleetMonitor::stop() {
  if (transport_) transport_->stop();
}

Status FleetMonitor::add_truth_pipe(const std::string& id, UniqueFd pipe) {
  const int flags = ::fcntl(pipe.get(), F_GETFL);
  if (flags < 0 || ::fcntl(pipe.get(), F_SETFL, flags | O_NONBLOCK) != 0)
    return Status::error("truth pipe of " + id + ": fcntl: " + std::strerror(errno));
  truth_pipes_.push_back(TruthPipe{id, std::move(pipe), {}});
  return Status();
}

void FleetMonitor::read_truth_pipes() {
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
    for (const daemon::TruthRecord& r : records)
      track.push_back(TruthSample{r.t_s, r.x_m, r.y_m, r.heading_rad});
  }
}

size_t FleetMonitor::receive() {
  read_truth_pipes();
  return transport_->receive_pending();
}

uint64_t FleetMonitor::kernel_drops() const {
  return transport_->kernel_drops();
}

uint16_t FleetMonitor::port() const {
  return transport_->bound_port();
}

double FleetMonitor::min_time_s(const std::vector<std::string>& ids) const {
  double least = -1;
  for (size_t i = 0; i < ids.size(); ++i) {
    auto t = kb_->get_double("agent." + ids[i] + ".time");
    if (!t) return -1;
    least = i == 0 ? *t : std::min(least, *t);
  }
  return least;
}

std::map<std::string, std::vector<TruthSample>> FleetMonitor::truth() const {
  std::lock_guard<std::mutex> guard(mutex_);
  return truth_;
}

}  // namespace flotilla::verify
