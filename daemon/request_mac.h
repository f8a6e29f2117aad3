// Authentication of shell requests that modify state: "mac <unix_ms> <hex hmac> <request>".
//
// The MAC is HMAC-SHA256, keyed with the fleet key (kb/key_file.h rules: 32 raw bytes, mode 0600 or 0400),
// over the text "<unix_ms> <request>". A verifier accepts a request when the MAC verifies (constant time),
// the timestamp is within kMaxRequestSkewMs of its clock, and the same MAC was not among the last
// kReplayWindow accepted ones. Format: docs/SHELL.md, "Authentication".
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "kb/key_file.h"
#include "kb/status.h"

namespace flotilla::daemon {

/// The key that signs shell requests (the same file format as the gossip key).
using RequestKey = kb::GossipKey;

/// One HMAC-SHA256 tag.
using RequestMac = std::array<uint8_t, 32>;

/// Largest accepted |verifier clock - request timestamp|, in milliseconds.
inline constexpr int64_t kMaxRequestSkewMs = 30'000;

/// How many accepted MACs a verifier remembers to refuse replays.
inline constexpr size_t kReplayWindow = 256;

/// Wall-clock time in milliseconds since the Unix epoch (the clock requests are stamped with).
int64_t unix_now_ms();

/// The MAC of `request` stamped `unix_ms`: HMAC-SHA256(key, "<unix_ms> <request>").
RequestMac request_mac(const RequestKey& key, int64_t unix_ms, std::string_view request);

/// The signed form of `request`: "mac <unix_ms> <64 lowercase hex digits> <request>".
std::string sign_request(const RequestKey& key, int64_t unix_ms, std::string_view request);

/// True if `text` starts with the word "mac" (a signed request, well formed or not).
bool is_signed_request(std::string_view text);

/// Checks signed requests against one key and remembers the accepted ones. Not thread-safe.
class RequestVerifier {
 public:
  explicit RequestVerifier(const RequestKey& key) : key_(key) {}
  ~RequestVerifier();
  RequestVerifier(const RequestVerifier&) = delete;
  RequestVerifier& operator=(const RequestVerifier&) = delete;

  /// Verifies `signed_text` (as sign_request() makes it) at wall time `now_ms`; on success sets `request` to
  /// the inner request (a view into `signed_text`) and remembers the MAC. Fails, naming the reason, on a
  /// malformed envelope, a wrong MAC, a timestamp more than kMaxRequestSkewMs away, or a replayed MAC.
  [[nodiscard]] Status verify(std::string_view signed_text, int64_t now_ms, std::string_view& request);

 private:
  RequestKey key_;
  std::array<RequestMac, kReplayWindow> accepted_{};
  size_t accepted_count_ = 0;  // total accepted; the newest is at (accepted_count_ - 1) % kReplayWindow
};

}  // namespace flotilla::daemon
