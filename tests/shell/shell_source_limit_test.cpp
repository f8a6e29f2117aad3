#include "daemon/shell_source_limit.h"

#include <gtest/gtest.h>

namespace flotilla::daemon {
namespace {

using std::chrono::milliseconds;

const auto kT0 = SourceRateLimit::Clock::time_point{} + std::chrono::hours(1);

int admitted(SourceRateLimit& limit, uint32_t source, int tries, SourceRateLimit::Clock::time_point at) {
  int n = 0;
  for (int k = 0; k < tries; ++k) n += limit.take(source, at) ? 1 : 0;
  return n;
}

// Tests that a source that used up its burst leaves another source's budget whole (issue 15, defect 12).
TEST(SourceRateLimit, OneSourceCannotUseAnothersBudget) {
  SourceRateLimit limit(/* rate_per_s = */ 10, /* burst = */ 10, kT0);
  EXPECT_EQ(admitted(limit, 0x7f000002, 1000, kT0), 10);
  EXPECT_EQ(admitted(limit, 0x7f000001, 1000, kT0), 10);
  EXPECT_EQ(limit.sources(), 2u);
}

// Tests that each source's bucket refills at the rate.
TEST(SourceRateLimit, RefillsEachSourceAtTheRate) {
  SourceRateLimit limit(/* rate_per_s = */ 10, /* burst = */ 5, kT0);
  EXPECT_EQ(admitted(limit, 1, 100, kT0), 5);
  EXPECT_FALSE(limit.take(1, kT0 + milliseconds(50)));
  EXPECT_TRUE(limit.take(1, kT0 + milliseconds(100)));
}

// Tests that the table never holds more than max_sources addresses: while it is full of busy sources, new
// ones share one overflow bucket, and sources idle for a refill time are forgotten to make room.
TEST(SourceRateLimit, BoundsTheTableAndSharesAnOverflowBucket) {
  SourceRateLimit limit(/* rate_per_s = */ 10, /* burst = */ 10, kT0, /* max_sources = */ 4);
  for (uint32_t s = 0; s < 4; ++s) EXPECT_TRUE(limit.take(s, kT0));
  // Spoofed addresses 100..199: one shared bucket of 10 between them all, and the table stays at 4.
  int overflow = 0;
  for (uint32_t s = 100; s < 200; ++s) overflow += limit.take(s, kT0) ? 1 : 0;
  EXPECT_EQ(overflow, 10);
  EXPECT_EQ(limit.sources(), 4u);
  // A second later the four are idle (their buckets full again): a new source gets a bucket of its own.
  EXPECT_EQ(admitted(limit, 500, 100, kT0 + std::chrono::seconds(1)), 10);
  EXPECT_EQ(limit.sources(), 1u);
}

}  // namespace
}  // namespace flotilla::daemon
