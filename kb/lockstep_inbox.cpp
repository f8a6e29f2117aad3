#include "kb/lockstep_inbox.h"

#include "kb/gossip_wire.h"

namespace flotilla::kb {

void LockstepInbox::note_arrival(WriterId sender, uint64_t sequence) {
  auto it = arrivals_.find(sender);
  if (it == arrivals_.end()) {
    if (arrivals_.size() >= kMaxSenders) return;
    it = arrivals_.emplace(sender, Arrivals{}).first;
  }
  Arrivals& a = it->second;
  if (sequence <= a.through) return;  // a duplicate
  if (sequence != a.through + 1) {
    a.ahead.insert(sequence);  // loopback may reorder datagrams sent from different CPUs
    return;
  }
  a.through = sequence;
  while (!a.ahead.empty() && *a.ahead.begin() == a.through + 1) {
    a.through = *a.ahead.begin();
    a.ahead.erase(a.ahead.begin());
  }
}

bool LockstepInbox::hold(std::span<const uint8_t> datagram) {
  GossipHeader h;
  size_t header_bytes = 0;
  if (parse_header(datagram, h, header_bytes) != WireError::kNone) return false;
  if (!domain_.empty() && h.domain != domain_) return false;
  if (held_.size() >= kMaxHeld) return false;
  note_arrival(h.sender, h.sequence);
  held_.emplace(std::make_tuple(h.sender, h.sequence, arrival_++),
                std::vector<uint8_t>(datagram.begin(), datagram.end()));
  return true;
}

std::optional<DeliveryLimit> LockstepInbox::first_missing(std::span<const DeliveryLimit> limits) const {
  for (const DeliveryLimit& l : limits) {
    auto it = arrivals_.find(l.sender);
    const uint64_t through = it == arrivals_.end() ? 0 : it->second.through;
    if (through < l.through) return DeliveryLimit{l.sender, through};
  }
  return std::nullopt;
}

bool LockstepInbox::complete(std::span<const DeliveryLimit> limits) const {
  return !first_missing(limits).has_value();
}

std::vector<std::vector<uint8_t>> LockstepInbox::take(std::span<const DeliveryLimit> limits) {
  std::vector<std::vector<uint8_t>> due;
  for (auto it = held_.begin(); it != held_.end();) {
    const auto& [sender, sequence, arrival] = it->first;
    (void)arrival;
    bool deliverable = true;
    for (const DeliveryLimit& l : limits) {
      if (l.sender == sender) {
        deliverable = sequence <= l.through;
        break;
      }
    }
    if (deliverable) {
      due.push_back(std::move(it->second));
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
  return due;
}

}  // namespace flotilla::kb
