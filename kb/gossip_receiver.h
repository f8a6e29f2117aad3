// The receive path of the gossip transport without sockets: one datagram in, records merged into the KB or
// the datagram counted and dropped. Every datagram is hostile until verified (docs/PROTOCOL.md, "Receiving").
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>

#include "kb/gossip_wire.h"
#include "kb/key_file.h"
#include "kb/knowledge_base.h"
#include "kb/replay_window.h"
#include "kb/transport_config.h"
#include "kb/transport_counters.h"

namespace flotilla::kb {

/// What handle_datagram() did with one datagram (each rejection has a counter of the same name).
enum class DatagramVerdict : uint8_t {
  kAccepted,     ///< verified and decoded; every record offered to the KB (applied or stale)
  kOwn,          ///< our own datagram looped back: ignored
  kDuplicateId,  ///< our sender id from another boot epoch: another agent uses our agent id; ignored
  kBadLength,
  kBadMagic,
  kBadVersion,
  kForeignDomain,
  kBadMac,
  kReplay,
  kMalformed,
};

/// Verifies, decodes and applies gossip datagrams. Not thread-safe: one thread calls handle_datagram().
class GossipReceiver {
 public:
  /// Called for every record received in an accepted datagram: `applied` when it won the merge, else it was
  /// stale (the KB already held that version or a newer one).
  using AppliedObserver = std::function<void(const Record& record, bool applied)>;
  /// Called once, on the first verified datagram that carries our sender id and a boot epoch other than
  /// ours, with that epoch: another agent runs with our agent id (or our datagrams of an earlier boot are
  /// replayed). Later ones are only counted.
  using DuplicateIdObserver = std::function<void(uint64_t other_epoch)>;

  /// A receiver for fleet `domain` that ignores datagrams from `self` and, when `key` is given, accepts only
  /// datagrams carrying a valid MAC under it (and, without a key, only datagrams without one). Datagrams
  /// longer than `max_datagram` bytes (kMinDatagramBytes..kMaxDatagramBytes) are rejected as bad length; a
  /// record whose clock is more than `max_clock_ahead` past the KB's clock is refused (records_clock_ahead).
  GossipReceiver(KnowledgeBase& kb, std::string domain, WriterId self, std::optional<GossipKey> key,
                 AtomicTransportCounters& counters, size_t max_datagram = kMaxDatagramBytes,
                 uint64_t max_clock_ahead = kDefaultMaxClockAhead);

  /// Handles one datagram: checks length, magic, version, flags, domain, own sender, MAC (constant time,
  /// before any record is parsed), replay window, then decodes every record and only then merges them with
  /// kb.apply_remote(), except records whose clock is implausibly far ahead of the KB's (refused one by one,
  /// counted). A rejected datagram changes nothing in the KB or the replay windows.
  DatagramVerdict handle_datagram(std::span<const uint8_t> datagram);

  /// True once for each batch of resync requests received since the last call.
  bool take_resync_request() { return resync_requested_.exchange(false, std::memory_order_acq_rel); }
  /// Puts back a request taken by take_resync_request() that could not be answered yet.
  void rearm_resync_request() { resync_requested_.store(true, std::memory_order_release); }

  /// Sets the observer of received records (call before the receive thread starts).
  void set_observer(AppliedObserver observer) { observer_ = std::move(observer); }

  /// Sets this agent's own boot epoch and who hears of a duplicate agent id (call before the receive thread
  /// starts). Until it is set, every verified datagram with our sender id counts as our own (ignored_own);
  /// from then on only those with `epoch` do, and the others are rejected_duplicate_id.
  void set_own_epoch(uint64_t epoch, DuplicateIdObserver on_duplicate) {
    own_epoch_ = epoch;
    on_duplicate_ = std::move(on_duplicate);
  }

  /// Number of senders with a replay window (bounded by kMaxSenders).
  size_t sender_count() const { return windows_.size(); }

  /// Most senders tracked; past it, windows of the senders heard from least recently are forgotten.
  static constexpr size_t kMaxSenders = 4096;

 private:
  DatagramVerdict count(DatagramVerdict verdict);
  void forget_oldest_sender();

  KnowledgeBase& kb_;
  const std::string domain_;
  const WriterId self_;
  const std::optional<GossipKey> key_;
  AtomicTransportCounters& counters_;
  const size_t max_datagram_;
  const uint64_t max_clock_ahead_;
  AppliedObserver observer_;
  std::optional<uint64_t> own_epoch_;
  DuplicateIdObserver on_duplicate_;
  bool duplicate_reported_ = false;
  std::atomic<bool> resync_requested_{false};
  struct SenderState {
    ReplayWindow window;
    uint64_t last_heard = 0;  // accepted-datagram tick, for eviction
  };
  std::unordered_map<WriterId, SenderState> windows_;
  uint64_t tick_ = 0;
  std::vector<Record> scratch_;
};

}  // namespace flotilla::kb
