// Lockstep delivery for SIL fleets (docs/PROTOCOL.md, "Lockstep delivery"). A receiver holds every datagram
// until the tick it belongs to, then releases it in one canonical order (sender, sequence), so what a vehicle
// knows at each tick does not depend on which process the kernel happened to run first.
//
// The rule: a datagram that fleet member S sent during tick N is applied by every other member at the start
// of its tick N+1, and never earlier. The receiver learns which datagrams those are from the lockstep gate
// (daemon/lockstep_gate.h): each member publishes the last sequence it had sent when it finished tick N.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "kb/record.h"

namespace flotilla::kb {

/// Deliver datagrams of `sender` up to sequence `through` (inclusive) now, and none after it.
struct DeliveryLimit {
  WriterId sender = 0;
  uint64_t through = 0;

  friend bool operator==(const DeliveryLimit&, const DeliveryLimit&) = default;
};

/// Datagrams held for lockstep delivery, and which sequences of each sender have arrived. Single-threaded.
class LockstepInbox {
 public:
  /// Holds only datagrams of `domain` (empty: any). Another fleet's datagram that reaches the socket (a
  /// reused port, a shared group) must not count as the arrival of a member's sequence.
  explicit LockstepInbox(std::string domain = {}) : domain_(std::move(domain)) {}

  /// Takes a copy of `datagram` and notes its sender and sequence. Returns false, keeping nothing, when its
  /// header does not parse or names another domain (the caller hands it to the receiver at once, which
  /// counts the rejection) or when kMaxHeld datagrams are already held.
  bool hold(std::span<const uint8_t> datagram);

  /// True when, for every limit, every sequence 1..through of that sender has arrived (held or released).
  bool complete(std::span<const DeliveryLimit> limits) const;

  /// The first limit whose datagrams have not all arrived, with `through` = the last sequence up to which
  /// all did (for messages); nullopt when complete.
  std::optional<DeliveryLimit> first_missing(std::span<const DeliveryLimit> limits) const;

  /// Hands `handle(span)` every held datagram that may be applied under `limits` (a listed sender's up to
  /// its limit; any sender not listed: all), in (sender, sequence) order, and forgets them. The rest stays.
  template <typename F>
  size_t release(std::span<const DeliveryLimit> limits, F&& handle) {
    std::vector<std::vector<uint8_t>> due = take(limits);
    for (const std::vector<uint8_t>& d : due) handle(std::span<const uint8_t>(d));
    return due.size();
  }

  /// Datagrams held now.
  size_t held() const { return held_.size(); }

  /// Most datagrams held at once (past it hold() refuses: the caller counts a drop).
  static constexpr size_t kMaxHeld = 65536;
  /// Most senders whose arrivals are tracked (past it, a new sender is not tracked and never completes).
  static constexpr size_t kMaxSenders = 4096;

 private:
  std::vector<std::vector<uint8_t>> take(std::span<const DeliveryLimit> limits);
  void note_arrival(WriterId sender, uint64_t sequence);

  std::string domain_;
  // Which sequences of a sender arrived: all of 1..through, plus the ones in `ahead`.
  struct Arrivals {
    uint64_t through = 0;
    std::set<uint64_t> ahead;
  };
  std::unordered_map<WriterId, Arrivals> arrivals_;
  // (sender, sequence, arrival number) -> bytes: iteration order is the canonical delivery order.
  std::map<std::tuple<WriterId, uint64_t, uint64_t>, std::vector<uint8_t>> held_;
  uint64_t arrival_ = 0;
};

}  // namespace flotilla::kb
