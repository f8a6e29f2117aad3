#include "kb/gossip_transport.h"

#include <poll.h>
#include <sodium.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "kb/boot_epoch.h"
#include "kb/codec.h"
#include "kb/gossip_wire.h"

namespace flotilla::kb {
namespace {

constexpr size_t kBatchSlots = 64;

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Status check_rate(const char* field, double v, double max) {
  if (!(v >= 0.0 && v <= max)) {
    return Status::error(std::string(field) + ": " + std::to_string(v) + " must be between 0 and " +
                         std::to_string(max) + " inclusive");
  }
  return Status();
}

Status resolve_all(const std::vector<Endpoint>& endpoints, std::vector<sockaddr_in>& out) {
  std::vector<sockaddr_in> resolved;
  for (const Endpoint& e : endpoints) {
    sockaddr_in a{};
    if (Status s = to_sockaddr(e, a); !s.ok()) return Status::error("peers: " + s.message());
    if (e.port == 0) return Status::error("peers: " + e.host + " has port 0");
    resolved.push_back(a);
  }
  out = std::move(resolved);
  return Status();
}

}  // namespace

GossipTransport::GossipTransport(KnowledgeBase& kb, const TransportConfig& config)
    : kb_(kb),
      config_(config),
      self_(writer_id_for(config.agent_id)),
      faults_(config.fault_seed, config.drop_rate, config.duplicate_rate, config.delay_ms),
      inbox_(config.domain) {}

Status GossipTransport::create(KnowledgeBase& kb, const TransportConfig& config,
                               std::unique_ptr<GossipTransport>& out) {
  if (Status s = validate_config(config); !s.ok()) return s;
  if (sodium_init() < 0) return Status::error("libsodium failed to initialise");
  std::unique_ptr<GossipTransport> t(new GossipTransport(kb, config));
  if (!config.key_file.empty()) {
    GossipKey key{};
    if (Status s = load_key_file(config.key_file, key); !s.ok()) return s;
    t->key_ = key;
  }
  if (config.state_dir.empty()) {
    t->epoch_ = realtime_epoch_us();
  } else if (Status s = next_boot_epoch(config.state_dir, t->epoch_); !s.ok()) {
    return s;
  }
  // Unicast ports are exclusive: two agents on one port (say two SIL missions whose port allocations
  // raced) would each receive some of the other's datagrams.
  const auto sharing = config.mode == TransportMode::kUnicast ? UdpSocket::PortSharing::kExclusive
                                                              : UdpSocket::PortSharing::kShared;
  if (Status s = UdpSocket::open(config.bind_host, config.port, sharing, t->socket_); !s.ok()) return s;
  t->port_ = t->socket_.local_port();

  std::vector<Endpoint> targets;
  switch (config.mode) {
    case TransportMode::kUnicast:
      targets = config.peers;
      break;
    case TransportMode::kBroadcast:
      if (Status s = t->socket_.enable_broadcast(); !s.ok()) return s;
      targets.push_back(config.broadcast);
      break;
    case TransportMode::kMulticast:
      if (Status s = t->socket_.join_multicast(config.group.host, config.multicast_interface); !s.ok())
        return s;
      targets.push_back(config.group);
      break;
  }
  for (Endpoint& e : targets) {
    if (e.port == 0) e.port = t->port_;  // broadcast/group port 0 = the port we bound
  }
  if (Status s = resolve_all(targets, t->destinations_); !s.ok()) return s;

  t->wake_.reset(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC));
  if (!t->wake_) return Status::error(std::string("eventfd: ") + std::strerror(errno));
  t->receiver_ = std::make_unique<GossipReceiver>(kb, config.domain, t->self_, t->key_, t->counters_,
                                                  config.max_datagram, config.max_clock_ahead);
  t->receiver_->set_own_epoch(t->epoch_, [raw = t.get()](uint64_t other_epoch) {
    raw->warn("gossip: another process is sending as agent " + raw->config_.agent_id + " (boot epoch " +
              std::to_string(other_epoch) + ", ours " + std::to_string(raw->epoch_) +
              "): two agents share one agent.id; its datagrams are ignored and counted as "
              "rejected_duplicate_id (logged once)");
  });
  if (!t->key_ && config.warn_unauthenticated) {
    t->warn("gossip: agent " + config.agent_id + " domain " + config.domain +
            " is UNAUTHENTICATED (no key_file): any host on the network can inject knowledge");
  }
  out = std::move(t);
  return Status();
}

void GossipTransport::warn(const std::string& message) const {
  if (config_.log_warning) {
    config_.log_warning(message);
  } else {
    std::fprintf(stderr, "%s\n", message.c_str());
  }
}

GossipTransport::~GossipTransport() {
  stop();
}

void GossipTransport::set_observer(RecordObserver observer) {
  observer_ = std::move(observer);
  if (observer_) {
    receiver_->set_observer([this](const Record& r, bool applied) {
      observer_(applied ? RecordEvent::kApplied : RecordEvent::kStale, r);
    });
  } else {
    receiver_->set_observer(nullptr);
  }
}

Status GossipTransport::set_faults(double drop_rate, double duplicate_rate, double delay_ms) {
  if (Status s = check_rate("drop_rate", drop_rate, 1.0); !s.ok()) return s;
  if (Status s = check_rate("duplicate_rate", duplicate_rate, 1.0); !s.ok()) return s;
  if (Status s = check_rate("delay_ms", delay_ms, 10000.0); !s.ok()) return s;
  faults_.set(drop_rate, duplicate_rate, delay_ms);
  return Status();
}

Status GossipTransport::set_peers(const std::vector<Endpoint>& peers) {
  if (config_.mode != TransportMode::kUnicast) return Status::error("peers: only used in unicast mode");
  std::vector<sockaddr_in> resolved;
  if (Status s = resolve_all(peers, resolved); !s.ok()) return s;
  std::lock_guard<std::mutex> guard(destinations_mutex_);
  destinations_ = std::move(resolved);
  return Status();
}

Status GossipTransport::start() {
  if (running_.load() || thread_.joinable()) return Status::error("gossip transport already started");
  running_.store(true);
  if (config_.receive_thread) {
    try {
      thread_ = std::thread([this] { receive_loop(); });
    } catch (const std::system_error& e) {
      running_.store(false);
      return Status::error(std::string("gossip receive thread: ") + e.what());
    }
  } else {
    caller_batch_ = std::make_unique<ReceiveBatch>(kBatchSlots, config_.max_datagram + 1);
  }
  if (config_.lockstep) {
    // Peers may not have bound their sockets yet; at the first send() (tick 0) every one has.
    ask_resync_.store(true, std::memory_order_release);
    return Status();
  }
  std::lock_guard<std::mutex> guard(send_mutex_);
  transmit({}, kFlagResyncRequest);
  AtomicTransportCounters::add(counters_.resync_requests_sent);
  return Status();
}

void GossipTransport::stop() {
  if (!thread_.joinable()) {
    running_.store(false);  // no receive thread: receive_pending() does nothing from now on
    return;
  }
  running_.store(false);
  const uint64_t one = 1;
  (void)!::write(wake_.get(), &one, sizeof(one));
  thread_.join();
}

void GossipTransport::transmit(std::span<const Record> records, uint8_t flags) {
  GossipHeader base;
  base.flags = flags;
  base.domain = config_.domain;
  base.sender = self_;
  base.epoch = epoch_;
  PackedDatagrams packed =
      pack_datagrams(base, records, config_.max_datagram, key_ ? &*key_ : nullptr, next_sequence_);
  if (packed.too_large != 0) {
    AtomicTransportCounters::add(counters_.records_too_large, packed.too_large);
  }
  std::vector<sockaddr_in> destinations;
  {
    std::lock_guard<std::mutex> guard(destinations_mutex_);
    destinations = destinations_;
  }
  // One sendmmsg for all copies (datagrams x destinations): a SIL fleet sends thousands per mission.
  const UdpSocket::SendTally tally = socket_.send_all(destinations, packed.datagrams);
  if (tally.sent != 0) {
    AtomicTransportCounters::add(counters_.datagrams_out, tally.sent);
    AtomicTransportCounters::add(counters_.bytes_out, tally.bytes);
  }
  if (tally.failed != 0) AtomicTransportCounters::add(counters_.send_errors, tally.failed);
  if (observer_) {
    for (const Record* r : packed.sent) observer_(RecordEvent::kSent, *r);
  }
}

void GossipTransport::send(double now_s) {
  std::lock_guard<std::mutex> guard(send_mutex_);
  std::vector<Record> deltas = kb_.collect_deltas();

  bool full = false;
  if (first_send_ || now_s >= next_resync_s_) full = true;
  if (receiver_->take_resync_request()) {
    if (now_s - last_answer_s_ >= kMinAnswerInterval_s) {
      full = true;
      last_answer_s_ = now_s;
    } else {
      // Too soon after the last answer: keep the request for a later send().
      // (Re-arming goes through the receiver's flag so concurrent requests coalesce.)
      receiver_->rearm_resync_request();
    }
  }
  if (full) {
    first_send_ = false;
    next_resync_s_ = now_s + config_.resync_s;
    resync_queue_ = kb_.records_written_by(self_);
    resync_cursor_ = 0;
    AtomicTransportCounters::add(counters_.resyncs_sent);
  }
  // Deltas first (they are the freshest), then the next slice of the resync round.
  std::vector<Record> out = std::move(deltas);
  size_t budget = kResyncBytesPerSend;
  while (resync_cursor_ < resync_queue_.size()) {
    const size_t size = encoded_size(resync_queue_[resync_cursor_]);
    if (size > budget && budget != kResyncBytesPerSend) break;
    budget = size > budget ? 0 : budget - size;
    out.push_back(std::move(resync_queue_[resync_cursor_++]));
  }
  if (resync_cursor_ >= resync_queue_.size()) {
    resync_queue_.clear();
    resync_cursor_ = 0;
  }
  if (ask_resync_.exchange(false, std::memory_order_acq_rel)) {
    transmit({}, kFlagResyncRequest);
    AtomicTransportCounters::add(counters_.resync_requests_sent);
  }
  if (!out.empty()) transmit(out, 0);
}

void GossipTransport::admit(std::span<const uint8_t> datagram, double now_s) {
  if (!faults_.active()) {
    on_datagram(datagram, now_s);
  } else if (!faults_.offer(datagram, now_s)) {
    AtomicTransportCounters::add(counters_.dropped_injected);
  }
}

void GossipTransport::on_datagram(std::span<const uint8_t> datagram, double now_s) {
  if (receiver_->handle_datagram(datagram) != DatagramVerdict::kAccepted) return;
  // First contact counts as the end of an outage too: our start-up request may have been lost.
  if (!heard_any_ || now_s - last_accepted_s_ > kSilenceBeforeResync_s)
    ask_resync_.store(true, std::memory_order_release);
  heard_any_ = true;
  last_accepted_s_ = now_s;
}

void GossipTransport::receive_loop() {
  // Slots hold max_datagram bytes plus one, so anything longer is seen as truncated and counted; a datagram
  // of exactly max_datagram + 1 bytes fits a slot and is rejected by the receiver's length check.
  ReceiveBatch batch(kBatchSlots, config_.max_datagram + 1);
  pollfd fds[2] = {{socket_.fd(), POLLIN, 0}, {wake_.get(), POLLIN, 0}};
  while (running_.load(std::memory_order_acquire)) {
    const int timeout_ms = faults_.ms_until_next(steady_s());
    fds[0].revents = fds[1].revents = 0;
    const int ready = ::poll(fds, 2, timeout_ms);
    if (ready < 0 && errno != EINTR) break;  // cannot happen with valid fds; stop rather than spin
    if (fds[1].revents != 0) {
      uint64_t value = 0;
      (void)!::read(wake_.get(), &value, sizeof(value));
    }
    if (fds[0].revents != 0) (void)drain(batch, steady_s());
    const double now = steady_s();
    faults_.release_due(now, [&](std::span<const uint8_t> d) { on_datagram(d, now); });
  }
}

size_t GossipTransport::drain(ReceiveBatch& batch, double now_s) {
  size_t total = 0;
  for (;;) {
    const size_t n = socket_.receive(batch);
    total += n;
    for (size_t i = 0; i < n; ++i) {
      std::span<const uint8_t> d = batch.datagram(i);
      AtomicTransportCounters::add(counters_.datagrams_in);
      AtomicTransportCounters::add(counters_.bytes_in, d.size());
      if (batch.truncated(i)) {
        AtomicTransportCounters::add(counters_.rejected_bad_length);
      } else if (!config_.lockstep || !inbox_.hold(d)) {
        admit(d, now_s);  // (in lockstep: no header to order it by, or the inbox is full)
      }
    }
    if (!config_.lockstep) {
      faults_.release_due(now_s, [&](std::span<const uint8_t> d) { on_datagram(d, now_s); });
    }
    if (n < batch.slots() || !running_.load(std::memory_order_relaxed)) break;
  }
  return total;
}

size_t GossipTransport::receive_pending() {
  if (!caller_batch_ || !running_.load(std::memory_order_acquire)) return 0;
  const double now = steady_s();
  if (!config_.lockstep) return drain(*caller_batch_, now);  // also releases fault-delayed datagrams due
  const size_t n = drain(*caller_batch_, now);
  inbox_.release({}, [&](std::span<const uint8_t> d) { admit(d, now); });
  faults_.release_due(now, [&](std::span<const uint8_t> d) { on_datagram(d, now); });
  return n;
}

bool GossipTransport::receive_through(std::span<const DeliveryLimit> limits, double now_s, int wait_ms) {
  if (!caller_batch_ || !running_.load(std::memory_order_acquire)) return true;
  (void)drain(*caller_batch_, now_s);
  bool complete = inbox_.complete(limits);
  // What a peer sent before the gate opened is in flight in the kernel (a loaded machine may defer loopback
  // delivery to ksoftirqd): wait for it rather than decide without it.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(wait_ms);
  while (!complete) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd fd{socket_.fd(), POLLIN, 0};
    (void)::poll(&fd, 1, static_cast<int>(std::min<int64_t>(left.count(), 10)));
    (void)drain(*caller_batch_, now_s);
    complete = inbox_.complete(limits);
  }
  inbox_.release(limits, [&](std::span<const uint8_t> d) { admit(d, now_s); });
  faults_.release_due(now_s, [&](std::span<const uint8_t> d) { on_datagram(d, now_s); });
  return complete;
}

}  // namespace flotilla::kb
