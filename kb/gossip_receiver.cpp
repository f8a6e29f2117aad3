#include "kb/gossip_receiver.h"

#include <algorithm>
#include <cstdint>

#include "kb/codec.h"

namespace flotilla::kb {

GossipReceiver::GossipReceiver(KnowledgeBase& kb, std::string domain, WriterId self,
                               std::optional<GossipKey> key, AtomicTransportCounters& counters,
                               size_t max_datagram, uint64_t max_clock_ahead)
    : kb_(kb),
      domain_(std::move(domain)),
      self_(self),
      key_(key),
      counters_(counters),
      max_datagram_(std::min(max_datagram, kMaxDatagramBytes)),
      max_clock_ahead_(max_clock_ahead) {}

DatagramVerdict GossipReceiver::count(DatagramVerdict verdict) {
  using C = AtomicTransportCounters;
  switch (verdict) {
    case DatagramVerdict::kAccepted:
      break;
    case DatagramVerdict::kOwn:
      C::add(counters_.ignored_own);
      break;
    case DatagramVerdict::kDuplicateId:
      C::add(counters_.rejected_duplicate_id);
      break;
    case DatagramVerdict::kBadLength:
      C::add(counters_.rejected_bad_length);
      break;
    case DatagramVerdict::kBadMagic:
      C::add(counters_.rejected_bad_magic);
      break;
    case DatagramVerdict::kBadVersion:
      C::add(counters_.rejected_bad_version);
      break;
    case DatagramVerdict::kForeignDomain:
      C::add(counters_.rejected_foreign_domain);
      break;
    case DatagramVerdict::kBadMac:
      C::add(counters_.rejected_bad_mac);
      break;
    case DatagramVerdict::kReplay:
      C::add(counters_.rejected_replay);
      break;
    case DatagramVerdict::kMalformed:
      C::add(counters_.rejected_malformed);
      break;
  }
  return verdict;
}

void GossipReceiver::forget_oldest_sender() {
  auto oldest = windows_.begin();
  for (auto it = windows_.begin(); it != windows_.end(); ++it) {
    if (it->second.last_heard < oldest->second.last_heard) oldest = it;
  }
  if (oldest != windows_.end()) windows_.erase(oldest);
}

DatagramVerdict GossipReceiver::handle_datagram(std::span<const uint8_t> datagram) {
  // Our own limit, not the protocol's: a datagram of max_datagram + 1 bytes is as wrong as a truncated one.
  if (datagram.size() > max_datagram_) return count(DatagramVerdict::kBadLength);
  GossipHeader h;
  size_t header_bytes = 0;
  switch (parse_header(datagram, h, header_bytes)) {
    case WireError::kNone:
      break;
    case WireError::kBadLength:
      return count(DatagramVerdict::kBadLength);
    case WireError::kBadMagic:
      return count(DatagramVerdict::kBadMagic);
    case WireError::kBadVersion:
      return count(DatagramVerdict::kBadVersion);
    case WireError::kMalformed:
      return count(DatagramVerdict::kMalformed);
  }
  // The domain is checked before the MAC so another fleet (with another key) shows up as foreign, not as an
  // attack; nothing else from the header is trusted until the MAC is verified.
  if (h.domain != domain_) return count(DatagramVerdict::kForeignDomain);
  const bool has_mac = (h.flags & kFlagAuthenticated) != 0;
  if (key_.has_value() != has_mac) return count(DatagramVerdict::kBadMac);
  if (key_.has_value() && !verify_mac(datagram, *key_)) return count(DatagramVerdict::kBadMac);
  // No agent has id 0 (writer_id_for() never returns it): a datagram claiming it is not from a peer.
  if (h.sender == 0) return count(DatagramVerdict::kMalformed);
  if (h.sender == self_) {
    // Our id, verified: our own datagram looped back, unless it comes from another boot epoch, which only
    // another process writing as us (two installs with one agent.id) or a replay of an earlier boot sends.
    if (!own_epoch_ || h.epoch == *own_epoch_) return count(DatagramVerdict::kOwn);
    if (!duplicate_reported_) {
      duplicate_reported_ = true;
      if (on_duplicate_) on_duplicate_(h.epoch);
    }
    return count(DatagramVerdict::kDuplicateId);
  }

  auto found = windows_.find(h.sender);
  if (found != windows_.end() && !found->second.window.check(h.epoch, h.sequence)) {
    return count(DatagramVerdict::kReplay);
  }
  if (found == windows_.end() && h.sequence == 0) return count(DatagramVerdict::kReplay);

  const size_t body_end = datagram.size() - (has_mac ? kMacBytes : 0);
  scratch_.clear();
  if (!decode_records(datagram.subspan(header_bytes, body_end - header_bytes), h.record_count,
                      LocalKeys::kReject, scratch_)
           .ok()) {
    return count(DatagramVerdict::kMalformed);
  }

  if (found == windows_.end()) {
    if (windows_.size() >= kMaxSenders) forget_oldest_sender();
    found = windows_.emplace(h.sender, SenderState{}).first;
  }
  found->second.window.commit(h.epoch, h.sequence);
  found->second.last_heard = ++tick_;

  // One bound for the whole datagram, from the clock before any of its records: a record may not raise the
  // bound for the next one. Saturating: near 2^64 - 1 there is nothing left to refuse.
  const uint64_t clock = kb_.clock();
  const uint64_t most = clock > UINT64_MAX - max_clock_ahead_ ? UINT64_MAX : clock + max_clock_ahead_;
  uint64_t applied = 0, stale = 0, rejected = 0, ahead = 0;
  for (const Record& r : scratch_) {
    if (r.version.clock > most) {
      ++ahead;
      continue;
    }
    switch (kb_.apply_remote(r)) {
      case ApplyResult::kApplied:
        ++applied;
        if (observer_) observer_(r, true);
        break;
      case ApplyResult::kStale:
        ++stale;
        if (observer_) observer_(r, false);
        break;
      case ApplyResult::kRejected:
        ++rejected;
        break;
    }
  }
  AtomicTransportCounters::add(counters_.records_applied, applied);
  AtomicTransportCounters::add(counters_.records_stale, stale);
  if (ahead != 0) AtomicTransportCounters::add(counters_.records_clock_ahead, ahead);
  if (rejected != 0) AtomicTransportCounters::add(counters_.rejected_malformed);
  if (h.flags & kFlagResyncRequest) {
    AtomicTransportCounters::add(counters_.resync_requests_received);
    resync_requested_.store(true, std::memory_order_release);
  }
  return DatagramVerdict::kAccepted;
}

}  // namespace flotilla::kb
