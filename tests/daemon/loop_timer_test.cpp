#include "daemon/loop_timer.h"

#include <gtest/gtest.h>
#include <unistd.h>

namespace flotilla::daemon {
namespace {

// Tests that virtual time advances exactly 1/hz per deadline (run or skipped), independent of the time scale.
TEST(LoopTimer, VirtualTimeAdvancesPerTick) {
  LoopTimer fast(10, 100);  // 10 Hz virtual, 100x: 1 ms wall per tick
  fast.start();
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(fast.wait());
  const LoopStats s = fast.stats();
  EXPECT_EQ(s.ticks, 20u);
  // The first wait is tick 0 at t = 0; a busy machine may skip deadlines, which still count.
  EXPECT_NEAR(fast.now_s(), static_cast<double>(19 + s.skipped) / 10.0, 1e-9);
}

// Tests that a tick running three periods long counts one overrun and skips ahead instead of bursting.
TEST(LoopTimer, OverrunSkipsAhead) {
  LoopTimer t(100, 1);  // 10 ms period
  t.start();
  ASSERT_TRUE(t.wait());
  ::usleep(35000);  // this "tick" takes 3.5 periods
  ASSERT_TRUE(t.wait());
  LoopStats s = t.stats();
  EXPECT_EQ(s.overruns, 1u);
  EXPECT_GE(t.now_s(), 0.04 - 1e-9);  // skipped deadlines still advance virtual time
  ASSERT_TRUE(t.wait());              // and the next wait sleeps normally: no second overrun
  EXPECT_EQ(t.stats().overruns, 1u);
}

// Tests that starting after the epoch (a daemon of a fleet that woke late) joins at the next deadline with
// virtual time to match, and counts it as one overrun with the skipped deadlines.
TEST(LoopTimer, LateStartCountsAsAnOverrun) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  const int64_t now_ns = int64_t{now.tv_sec} * 1'000'000'000 + now.tv_nsec;
  LoopTimer t(100, 1);           // 10 ms period
  t.start(now_ns - 55'000'000);  // tick 0 was 55 ms ago
  ASSERT_TRUE(t.wait());
  const LoopStats s = t.stats();
  EXPECT_EQ(s.overruns, 1u);
  EXPECT_GE(s.skipped, 6u);
  EXPECT_NEAR(t.now_s(), static_cast<double>(s.skipped) / 100.0, 1e-9);
}

// Tests that lateness percentiles are reported once ticks have run.
TEST(LoopTimer, ReportsLateness) {
  LoopTimer t(200, 1);
  t.start();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(t.wait());
  LoopStats s = t.stats();
  EXPECT_GE(s.lateness_p99_us, s.lateness_p50_us);
  EXPECT_GE(s.lateness_max_us, s.lateness_p99_us);
}

}  // namespace
}  // namespace flotilla::daemon
