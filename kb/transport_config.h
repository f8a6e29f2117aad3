// Configuration of the UDP gossip transport: mode, endpoints, limits, key, faults. Wire format:
// docs/PROTOCOL.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "kb/status.h"

namespace flotilla::kb {

/// How datagrams reach the other agents.
enum class TransportMode : uint8_t {
  kUnicast,    ///< one copy to each configured peer
  kBroadcast,  ///< one copy to the broadcast address (e.g. 127.255.255.255 on loopback)
  kMulticast,  ///< one copy to the group, sent through multicast_interface, loopback on
};

/// A numeric IPv4 address and UDP port. Port 0 in broadcast/group means "the port this transport bound".
struct Endpoint {
  std::string host;
  uint16_t port = 0;

  friend bool operator==(const Endpoint&, const Endpoint&) = default;
};

/// Parses "a.b.c.d:port" (numeric IPv4, port 0..65535). On error `out` is unchanged and the message says why.
[[nodiscard]] Status parse_endpoint(std::string_view text, Endpoint& out);

/// Smallest and largest accepted max_datagram, in bytes of UDP payload.
inline constexpr size_t kMinDatagramBytes = 256;
inline constexpr size_t kMaxDatagramBytes = 65507;
/// Longest fleet domain name, in bytes.
inline constexpr size_t kMaxDomainBytes = 32;
/// Default and largest accepted max_clock_ahead: how far past our Lamport clock a received record's clock may
/// be. 2^32 is years of writes at any loop rate; 2^62 still leaves a quarter of the clock space.
inline constexpr uint64_t kDefaultMaxClockAhead = uint64_t{1} << 32;
inline constexpr uint64_t kLargestMaxClockAhead = uint64_t{1} << 62;

/// Everything GossipTransport::create() needs. Defaults are the documented defaults (docs/CONFIG.md).
struct TransportConfig {
  TransportMode mode = TransportMode::kUnicast;
  std::string agent_id;  ///< e.g. "boat3"; the sender id on the wire is writer_id_for(agent_id)
  std::string domain =
      "flotilla";  ///< fleet name, 1..32 printable bytes; other domains are ignored (counted)
  std::string bind_host = "0.0.0.0";
  uint16_t port = 40000;        ///< where we listen; 0 = ephemeral (see GossipTransport::bound_port())
  std::vector<Endpoint> peers;  ///< unicast targets
  Endpoint broadcast{"127.255.255.255", 40000};
  Endpoint group{"239.255.0.1", 40000};
  std::string multicast_interface = "127.0.0.1";  ///< IPv4 address of the interface for IP_MULTICAST_IF
  size_t max_datagram = 1200;                     ///< bytes, whole UDP payload including header and MAC
  double resync_s = 5.0;                          ///< anti-entropy period, seconds of the caller's clock
  /// A received record whose clock is more than this past our Lamport clock is refused (records_clock_ahead):
  /// one forged record must not push the clock to 2^64-1. 1..kLargestMaxClockAhead.
  uint64_t max_clock_ahead = kDefaultMaxClockAhead;
  std::string key_file;       ///< 32 raw bytes, mode 0600/0400, ours; empty = unauthenticated
  std::string state_dir;      ///< where boot_epoch persists; empty = epoch from the realtime clock
  double drop_rate = 0;       ///< receive fault injection: probability a datagram is dropped, 0..1
  double duplicate_rate = 0;  ///< probability a datagram is handled twice, 0..1
  double delay_ms = 0;        ///< each datagram is held a uniform random 0..delay_ms ms (reorders), 0..10000
  uint64_t fault_seed = 1;    ///< seed of the fault injection generator
  bool warn_unauthenticated =
      true;  ///< print the one-line warning when there is no key (off for SIL monitors)
  /// Where the transport's warnings go (UNAUTHENTICATED from create(); a duplicate agent id from the
  /// receiving thread, so it must be thread-safe); empty = one line on stderr.
  std::function<void(const std::string& message)> log_warning;
  /// true: a receive thread applies datagrams as they arrive. false: no thread; the owner calls
  /// GossipTransport::receive_pending() (e.g. once per loop tick), which saves a thread wake-up per datagram.
  bool receive_thread = true;
  /// SIL lockstep delivery (needs receive_thread false): received datagrams are held in a LockstepInbox and
  /// applied by GossipTransport::receive_through() in canonical order; the silence timer runs on the caller's
  /// clock; start()'s resync request goes out with the first send() (every peer is bound by then).
  bool lockstep = false;
};

/// Checks every field of `config` and returns the first problem, naming the field, value and limit.
[[nodiscard]] Status validate_config(const TransportConfig& config);

/// "unicast", "broadcast", "multicast".
std::string_view mode_name(TransportMode mode);

}  // namespace flotilla::kb
