// Rate limits per source address: one flooding host uses up its own budget, not the shell's whole one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "daemon/shell_rate_limit.h"

namespace flotilla::daemon {

/// A TokenBucket for each IPv4 source address (`rate_per_s`, burst `burst`), for at most `max_sources`
/// addresses at a time. A source idle long enough for its bucket to refill is forgotten (a fresh bucket is
/// the same as a full one); while the table is full of busy sources, new ones share one overflow bucket, so
/// a flood from spoofed addresses costs bounded memory and time. Not thread-safe.
/// @see TokenBucket, the shell's global limit, which is taken only after this one admits.
class SourceRateLimit {
 public:
  using Clock = TokenBucket::Clock;

  /// Most addresses with a bucket of their own.
  static constexpr size_t kDefaultMaxSources = 1024;

  /// @pre rate_per_s > 0, burst >= 1, max_sources >= 1.
  SourceRateLimit(double rate_per_s, double burst, Clock::time_point now,
                  size_t max_sources = kDefaultMaxSources);

  /// Takes one token from `source_ipv4`'s bucket (host byte order) at `now` (monotonic, never earlier than
  /// the last call); false if it has none left.
  bool take(uint32_t source_ipv4, Clock::time_point now);

  /// Addresses that have a bucket of their own now.
  size_t sources() const { return buckets_.size(); }

 private:
  struct Source {
    TokenBucket bucket;
    Clock::time_point last_seen;
  };
  void forget_idle(Clock::time_point now);

  const double rate_per_s_;
  const double burst_;
  const size_t max_sources_;
  const Clock::duration refill_time_;  // burst / rate: after this long idle a bucket is full again
  std::unordered_map<uint32_t, Source> buckets_;
  TokenBucket overflow_;
  Clock::time_point next_sweep_;
};

}  // namespace flotilla::daemon
