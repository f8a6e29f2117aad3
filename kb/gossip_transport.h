// Knowledge gossip over UDP: the KB's modified globals go out as small, independently decodable datagrams; a
// receive thread merges what peers send. Unicast, broadcast or multicast; optional HMAC-SHA256 with replay
// protection; anti-entropy resync. Wire format: docs/PROTOCOL.md.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "kb/gossip_faults.h"
#include "kb/gossip_receiver.h"
#include "kb/key_file.h"
#include "kb/knowledge_base.h"
#include "kb/lockstep_inbox.h"
#include "kb/status.h"
#include "kb/transport_config.h"
#include "kb/transport_counters.h"
#include "kb/udp_socket.h"
#include "kb/unique_fd.h"

namespace flotilla::kb {

/// One agent's gossip endpoint. send() belongs to the daemon loop thread; everything else is thread-safe.
class GossipTransport {
 public:
  /// What happened to a record the observer is told about.
  enum class RecordEvent : uint8_t {
    kSent,     ///< sent (loop thread)
    kApplied,  ///< received and applied: it won the merge (receive thread, or the loop's)
    kStale,    ///< received, but the KB already held that version or a newer one
  };
  /// Called for every record sent and every record received in an accepted datagram. For SIL recording;
  /// must not block.
  using RecordObserver = std::function<void(RecordEvent event, const Record& record)>;

  /// Opens the socket (exclusive in unicast; SO_REUSEADDR, multicast join, broadcast enable otherwise), loads
  /// the key (refuses a mode other
  /// other than 0600/0400, another owner or a length other than 32 with a clear message), loads and
  /// increments the boot epoch. Does not start threads. Without a key it warns (config.log_warning, or
  /// stderr) that the transport is unauthenticated. On error `out` is unchanged and the message names the
  /// field and the reason.
  [[nodiscard]] static Status create(KnowledgeBase& kb, const TransportConfig& config,
                                     std::unique_ptr<GossipTransport>& out);
  ~GossipTransport();  ///< stops the receive thread
  GossipTransport(const GossipTransport&) = delete;
  GossipTransport& operator=(const GossipTransport&) = delete;

  /// Starts the receive thread (unless config.receive_thread is false) and sends a resync request (in
  /// lockstep: with the first send()). Fails if already started or the thread cannot start.
  [[nodiscard]] Status start();
  /// Stops and joins the receive thread (idempotent). Delayed (fault-injected) datagrams still held are lost.
  void stop();

  /// Without a receive thread (config.receive_thread false): handles every datagram waiting on the socket
  /// and every fault-delayed one now due, on the caller's thread, without blocking. Returns how many
  /// datagrams were read. One thread at a time; does nothing (returns 0) before start(), after stop() or when
  /// the transport has its own receive thread.
  size_t receive_pending();

  /// Lockstep (config.lockstep): reads the socket, waits up to `wait_ms` wall ms for every datagram that each
  /// sender in `limits` sent up to its limit, then applies those, and any datagram of a sender not listed, in
  /// (sender, sequence) order; datagrams past a limit stay held for a later call. `now_s` is the caller's
  /// (virtual) clock: fault delays and the silence timer run on it. Returns false if some datagram within the
  /// limits had not arrived in time (what did arrive is applied). Same threading as receive_pending().
  bool receive_through(std::span<const DeliveryLimit> limits, double now_s, int wait_ms);

  /// The sequence number of the last datagram sent (0 before the first). Loop thread.
  uint64_t last_sequence_sent() const { return next_sequence_ - 1; }

  /// Called from the daemon loop at send.hz with the loop's (possibly virtual) clock in seconds: collects the
  /// KB's deltas and sends them (datagrams of at most max_datagram, each independently decodable). The first
  /// call, every resync_s, and after a peer's resync request (at most once per kMinAnswerInterval_s) it also
  /// re-sends this agent's own globals, at most kResyncBytesPerSend bytes per call.
  void send(double now_s);

  /// Smallest interval between two full re-sends triggered by requests, seconds of the caller's clock.
  static constexpr double kMinAnswerInterval_s = 0.05;
  /// A gap in verified traffic longer than this (seconds of the receiving clock: wall time, or virtual time
  /// in lockstep) counts as an outage: the next send() requests a resync.
  static constexpr double kSilenceBeforeResync_s = 1.0;
  /// Most bytes of resync records sent in one send() call (the rest follow on the next calls).
  static constexpr size_t kResyncBytesPerSend = 64 * 1024;

  /// A snapshot of the counters.
  TransportCounters counters() const { return counters_.snapshot(); }
  /// Datagrams the kernel dropped because the receive buffer was full (never counted in counters()).
  uint64_t kernel_drops() const { return socket_.kernel_drops(); }
  /// The port the socket is bound to (the real one when config.port is 0).
  uint16_t bound_port() const { return port_; }
  /// This start's boot epoch (strictly increasing across restarts when state_dir is set).
  uint64_t boot_epoch() const { return epoch_; }
  /// Whether datagrams carry and require a MAC.
  bool authenticated() const { return key_.has_value(); }

  /// Sets the observer. Call before start().
  void set_observer(RecordObserver observer);

  /// Changes fault injection at run time (e.g. drop_rate = 1 to cut the agent off). Fails on out-of-range
  /// values, keeping the old ones.
  [[nodiscard]] Status set_faults(double drop_rate, double duplicate_rate, double delay_ms);

  /// Replaces the unicast peer list at run time (each a numeric host with a non-zero port).
  [[nodiscard]] Status set_peers(const std::vector<Endpoint>& peers);

 private:
  GossipTransport(KnowledgeBase& kb, const TransportConfig& config);
  void receive_loop();
  size_t drain(ReceiveBatch& batch, double now_s);              // reads the socket dry, batch by batch
  void admit(std::span<const uint8_t> datagram, double now_s);  // through fault injection to on_datagram
  void transmit(std::span<const Record> records, uint8_t flags);
  void warn(const std::string& message) const;  // through config_.log_warning, or to stderr

  KnowledgeBase& kb_;
  const TransportConfig config_;
  const WriterId self_;
  std::optional<GossipKey> key_;
  uint64_t epoch_ = 0;
  uint16_t port_ = 0;
  UdpSocket socket_;
  UniqueFd wake_;  // eventfd: written by stop() to end poll()
  AtomicTransportCounters counters_;
  std::unique_ptr<GossipReceiver> receiver_;
  ReceiveFaults faults_;
  RecordObserver observer_;

  std::mutex destinations_mutex_;
  std::vector<sockaddr_in> destinations_;  // guarded by destinations_mutex_

  std::mutex send_mutex_;  // send(), start()'s request: sequence numbers and resync state
  uint64_t next_sequence_ = 1;
  bool first_send_ = true;
  double next_resync_s_ = 0;
  double last_answer_s_ = -1e300;
  std::vector<Record> resync_queue_;  // own globals still to re-send this round
  size_t resync_cursor_ = 0;

  std::thread thread_;
  std::atomic<bool> running_{false};
  std::unique_ptr<ReceiveBatch> caller_batch_;  // receive_pending()'s buffers (no receive thread)
  LockstepInbox inbox_;                         // config.lockstep: datagrams held until their tick

  // Back from an outage: when a verified datagram arrives first, or after kSilenceBeforeResync without any,
  // the next send() asks the peers for a resync, so the agent converges within one round trip instead of
  // waiting for the periodic resync.
  void on_datagram(std::span<const uint8_t> datagram, double now_s);
  double last_accepted_s_ = 0;  // receiving thread only
  bool heard_any_ = false;      // receiving thread only
  std::atomic<bool> ask_resync_{false};
};

}  // namespace flotilla::kb
