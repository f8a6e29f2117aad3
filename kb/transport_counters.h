// What the gossip transport counts: traffic in and out, records applied, and every reason a datagram was
// dropped.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string_view>

namespace flotilla::kb {

/// A snapshot of the transport's counters (all monotonic since create()).
struct TransportCounters {
  uint64_t datagrams_in = 0;          ///< datagrams read from the socket (before fault injection)
  uint64_t datagrams_out = 0;         ///< datagrams handed to the kernel (one per destination)
  uint64_t bytes_in = 0;              ///< UDP payload bytes read
  uint64_t bytes_out = 0;             ///< UDP payload bytes sent
  uint64_t records_applied = 0;       ///< remote records that won the merge
  uint64_t records_stale = 0;         ///< remote records the KB already had (or a newer version)
  uint64_t records_clock_ahead = 0;   ///< remote records refused: clock more than max_clock_ahead past ours
  uint64_t rejected_bad_length = 0;   ///< shorter than a header, longer than the limit, or truncated by recv
  uint64_t rejected_bad_magic = 0;    ///< first 4 bytes are not "FLGS"
  uint64_t rejected_bad_version = 0;  ///< protocol version other than 1
  uint64_t rejected_foreign_domain = 0;   ///< another fleet's domain
  uint64_t rejected_bad_mac = 0;          ///< MAC missing, present when not expected, or wrong
  uint64_t rejected_replay = 0;           ///< lower boot epoch, sequence too old, or already seen
  uint64_t rejected_malformed = 0;        ///< bad flags, header fields or records (nothing of it applied)
  uint64_t dropped_injected = 0;          ///< dropped by drop_rate fault injection
  uint64_t resyncs_sent = 0;              ///< full re-sends of this agent's own globals
  uint64_t resync_requests_sent = 0;      ///< resync request datagrams sent
  uint64_t ignored_own = 0;               ///< our own datagrams looped back (broadcast/multicast)
  uint64_t rejected_duplicate_id = 0;     ///< our sender id from another boot epoch (an agent id used twice)
  uint64_t send_errors = 0;               ///< sendto failures (datagram lost, never retried)
  uint64_t records_too_large = 0;         ///< records that cannot fit one max_datagram datagram (never sent)
  uint64_t resync_requests_received = 0;  ///< valid resync requests from peers
};

/// One counter: its name (`stats` prints it as `transport.<name>`; docs/PROTOCOL.md, "Counters") and field.
struct TransportCounterField {
  std::string_view name;
  uint64_t TransportCounters::*field;
};

/// Every counter, in the order `stats` prints them. A new counter goes here too (a static_assert checks the
/// count); names never change meaning.
inline constexpr std::array<TransportCounterField, 22> kTransportCounterFields = {{
    {"datagrams_in", &TransportCounters::datagrams_in},
    {"datagrams_out", &TransportCounters::datagrams_out},
    {"bytes_in", &TransportCounters::bytes_in},
    {"bytes_out", &TransportCounters::bytes_out},
    {"records_applied", &TransportCounters::records_applied},
    {"records_stale", &TransportCounters::records_stale},
    {"records_clock_ahead", &TransportCounters::records_clock_ahead},
    {"records_too_large", &TransportCounters::records_too_large},
    {"rejected_bad_length", &TransportCounters::rejected_bad_length},
    {"rejected_bad_magic", &TransportCounters::rejected_bad_magic},
    {"rejected_bad_version", &TransportCounters::rejected_bad_version},
    {"rejected_foreign_domain", &TransportCounters::rejected_foreign_domain},
    {"rejected_bad_mac", &TransportCounters::rejected_bad_mac},
    {"rejected_replay", &TransportCounters::rejected_replay},
    {"rejected_malformed", &TransportCounters::rejected_malformed},
    {"rejected_duplicate_id", &TransportCounters::rejected_duplicate_id},
    {"ignored_own", &TransportCounters::ignored_own},
    {"dropped_injected", &TransportCounters::dropped_injected},
    {"send_errors", &TransportCounters::send_errors},
    {"resyncs_sent", &TransportCounters::resyncs_sent},
    {"resync_requests_sent", &TransportCounters::resync_requests_sent},
    {"resync_requests_received", &TransportCounters::resync_requests_received},
}};
static_assert(sizeof(TransportCounters) == kTransportCounterFields.size() * sizeof(uint64_t),
              "every TransportCounters field must be listed in kTransportCounterFields");

/// The live counters, updated from the send and receive threads with relaxed atomics.
struct AtomicTransportCounters {
  std::atomic<uint64_t> datagrams_in{0}, datagrams_out{0}, bytes_in{0}, bytes_out{0}, records_applied{0},
      records_stale{0}, records_clock_ahead{0}, rejected_bad_length{0}, rejected_bad_magic{0},
      rejected_bad_version{0}, rejected_foreign_domain{0}, rejected_bad_mac{0}, rejected_replay{0},
      rejected_malformed{0}, dropped_injected{0}, resyncs_sent{0}, resync_requests_sent{0}, ignored_own{0},
      rejected_duplicate_id{0}, send_errors{0}, records_too_large{0}, resync_requests_received{0};

  /// Adds `n` to `counter` (relaxed).
  static void add(std::atomic<uint64_t>& counter, uint64_t n = 1) {
    counter.fetch_add(n, std::memory_order_relaxed);
  }

  /// A consistent-enough copy (each field read once, relaxed).
  TransportCounters snapshot() const {
    auto r = [](const std::atomic<uint64_t>& a) { return a.load(std::memory_order_relaxed); };
    TransportCounters c;
    c.datagrams_in = r(datagrams_in);
    c.datagrams_out = r(datagrams_out);
    c.bytes_in = r(bytes_in);
    c.bytes_out = r(bytes_out);
    c.records_applied = r(records_applied);
    c.records_stale = r(records_stale);
    c.records_clock_ahead = r(records_clock_ahead);
    c.rejected_bad_length = r(rejected_bad_length);
    c.rejected_bad_magic = r(rejected_bad_magic);
    c.rejected_bad_version = r(rejected_bad_version);
    c.rejected_foreign_domain = r(rejected_foreign_domain);
    c.rejected_bad_mac = r(rejected_bad_mac);
    c.rejected_replay = r(rejected_replay);
    c.rejected_malformed = r(rejected_malformed);
    c.dropped_injected = r(dropped_injected);
    c.resyncs_sent = r(resyncs_sent);
    c.resync_requests_sent = r(resync_requests_sent);
    c.ignored_own = r(ignored_own);
    c.rejected_duplicate_id = r(rejected_duplicate_id);
    c.send_errors = r(send_errors);
    c.records_too_large = r(records_too_large);
    c.resync_requests_received = r(resync_requests_received);
    return c;
  }
};

}  // namespace flotilla::kb
