#include "daemon/shell_source_limit.h"

#include <chrono>

namespace flotilla::daemon {

SourceRateLimit::SourceRateLimit(double rate_per_s, double burst, Clock::time_point now, size_t max_sources)
    : rate_per_s_(rate_per_s),
      burst_(burst),
      max_sources_(max_sources),
      refill_time_(
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(burst / rate_per_s))),
      overflow_(rate_per_s, burst, now),
      next_sweep_(now) {}

void SourceRateLimit::forget_idle(Clock::time_point now) {
  // At most one sweep per refill time: a flood of new addresses cannot make every datagram scan the table.
  if (now < next_sweep_) return;
  next_sweep_ = now + refill_time_;
  std::erase_if(buckets_, [&](const auto& entry) { return now - entry.second.last_seen >= refill_time_; });
}

bool SourceRateLimit::take(uint32_t source_ipv4, Clock::time_point now) {
  auto found = buckets_.find(source_ipv4);
  if (found == buckets_.end()) {
    if (buckets_.size() >= max_sources_) forget_idle(now);
    if (buckets_.size() >= max_sources_) return overflow_.take(now);
    found = buckets_.emplace(source_ipv4, Source{TokenBucket(rate_per_s_, burst_, now), now}).first;
  }
  found->second.last_seen = now;
  return found->second.bucket.take(now);
}

}  // namespace flotilla::daemon
