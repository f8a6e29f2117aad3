// Feeds arbitrary datagrams through the full gossip receive path (GossipReceiver::handle_datagram, no
// sockets). The first byte picks the receiver: even = unauthenticated, odd = keyed; for the keyed one, bit 1
// set means the fuzzer's bytes get a valid MAC appended (all-zero key), so the records behind the MAC check
// are explored too. Invariants: a rejected datagram changes nothing in the KB, no local key ever enters
// it, and a tombstone (type 6) an accepted datagram carried leaves its key absent unless a newer value holds
// it.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "kb/codec.h"
#include "kb/gossip_receiver.h"
#include "kb/gossip_wire.h"

namespace {

using namespace flotilla::kb;

struct Receivers {
  KnowledgeBase kb_plain{writer_id_for("fuzz")};
  KnowledgeBase kb_keyed{writer_id_for("fuzz")};
  AtomicTransportCounters counters;
  GossipReceiver plain{kb_plain, "flotilla", writer_id_for("fuzz"), std::nullopt, counters};
  GossipReceiver keyed{kb_keyed, "flotilla", writer_id_for("fuzz"), GossipKey{}, counters};  // all-zero key
};

// After an accepted datagram, each tombstone it carried (unless refused for its clock) either won, so the key
// reads as absent, or lost to a strictly newer value the key now holds.
void check_tombstones(std::span<const uint8_t> datagram, const KnowledgeBase& kb, uint64_t clock_before) {
  GossipHeader h;
  size_t header_bytes = 0;
  if (parse_header(datagram, h, header_bytes) != WireError::kNone) std::abort();
  const size_t end = datagram.size() - ((h.flags & kFlagAuthenticated) != 0 ? kMacBytes : 0);
  std::vector<Record> records;
  if (!decode_records(datagram.subspan(header_bytes, end - header_bytes), h.record_count, LocalKeys::kReject,
                      records)
           .ok())
    std::abort();
  for (const Record& r : records) {
    if (!is_deleted(r.value) ||
        r.version.clock - std::min(r.version.clock, clock_before) > kDefaultMaxClockAhead)
      continue;
    const std::optional<Record> held = kb.get_record(r.key);
    if (held && !(held->version > r.version)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Receivers r;
  if (size == 0) return 0;
  const bool use_key = (data[0] & 1) != 0;
  KnowledgeBase& kb = use_key ? r.kb_keyed : r.kb_plain;
  GossipReceiver& rx = use_key ? r.keyed : r.plain;
  const uint64_t clock_before = kb.clock();
  const size_t size_before = kb.size();
  std::vector<uint8_t> datagram(data + 1, data + size);
  if (use_key && (data[0] & 2) != 0) append_mac(datagram, GossipKey{});  // signed: past the MAC check
  const DatagramVerdict v = rx.handle_datagram(datagram);
  if (v != DatagramVerdict::kAccepted && (kb.clock() != clock_before || kb.size() != size_before))
    std::abort();
  if (kb.size() != size_before && !kb.records(".").empty()) std::abort();
  if (v == DatagramVerdict::kAccepted) check_tombstones(datagram, kb, clock_before);
  return 0;
}
