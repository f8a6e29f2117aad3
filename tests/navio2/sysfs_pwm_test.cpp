#include "hal/navio2/sysfs_pwm.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "tests/navio2/temp_tree.h"

namespace flotilla::hal::navio2 {
namespace {

using testing::TempTree;

// Creates pwmN with its attribute files, as the kernel does on export.
void make_channel(const TempTree& t, unsigned n) {
  const std::string dir = "pwm" + std::to_string(n) + "/";
  t.write(dir + "period", "0\n");
  t.write(dir + "duty_cycle", "0\n");
  t.write(dir + "enable", "0\n");
}

// Tests that opening an exported channel sets the 20 ms period, zero duty and disabled, without exporting.
TEST(SysfsPwm, OpenConfiguresExportedChannel) {
  TempTree t;
  t.write("export", "");
  make_channel(t, 0);
  auto pwm = SysfsPwm::open(t.root(), 0);
  ASSERT_TRUE(pwm.ok()) << pwm.error();
  EXPECT_EQ(t.read("pwm0/period"), "20000000");
  EXPECT_EQ(t.read("pwm0/duty_cycle"), "0");
  EXPECT_EQ(t.read("pwm0/enable"), "0");
  EXPECT_EQ(t.read("export"), "");
}

// Tests that a pulse in microseconds is written as nanoseconds and enable writes 1.
TEST(SysfsPwm, WritesPulseInNanoseconds) {
  TempTree t;
  t.write("export", "");
  make_channel(t, 3);
  auto pwm = SysfsPwm::open(t.root(), 3);
  ASSERT_TRUE(pwm.ok()) << pwm.error();
  ASSERT_TRUE((pwm.value())->set_pulse_us(1500).ok());
  ASSERT_TRUE((pwm.value())->set_enabled(true).ok());
  EXPECT_EQ(t.read("pwm3/duty_cycle"), "1500000");
  EXPECT_EQ(t.read("pwm3/enable"), "1");
}

// Tests that a duty above the period is refused with both numbers and nothing is written.
TEST(SysfsPwm, RejectsDutyAbovePeriod) {
  TempTree t;
  t.write("export", "");
  make_channel(t, 0);
  auto pwm = SysfsPwm::open(t.root(), 0);
  ASSERT_TRUE(pwm.ok()) << pwm.error();
  const Status s = (pwm.value())->set_duty_ns(30'000'000);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "duty_ns 30000000 exceeds period_ns 20000000");
  EXPECT_EQ(t.read("pwm0/duty_cycle"), "0");
}

// Tests that shortening the period below the duty zeroes the duty first.
TEST(SysfsPwm, LowersDutyBeforeShorterPeriod) {
  TempTree t;
  t.write("export", "");
  make_channel(t, 0);
  auto pwm = SysfsPwm::open(t.root(), 0);
  ASSERT_TRUE(pwm.ok()) << pwm.error();
  ASSERT_TRUE((pwm.value())->set_pulse_us(2000).ok());
  ASSERT_TRUE((pwm.value())->set_period_ns(1'000'000).ok());
  EXPECT_EQ(t.read("pwm0/duty_cycle"), "0");
  EXPECT_EQ(t.read("pwm0/period"), "1000000");
}

// Tests that a missing channel is exported, that an export that has not produced the channel yet fails at
// once (no waiting on the loop thread) naming the directory, and that a later open succeeds once it is there.
TEST(SysfsPwm, UnfinishedExportFailsAtOnceAndALaterOpenSucceeds) {
  TempTree t;
  t.write("export", "");
  const auto start = std::chrono::steady_clock::now();
  auto pwm = SysfsPwm::open(t.root(), 5);
  // A behaviour bound, not a benchmark: the old code slept up to 1 s here.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(50));
  ASSERT_FALSE(pwm.ok());
  EXPECT_EQ(pwm.error(), (t.root() / "pwm5").string() + " did not appear after export (not ready yet)");
  EXPECT_EQ(t.read("export"), "5");
  make_channel(t, 5);
  auto later = SysfsPwm::open(t.root(), 5);
  ASSERT_TRUE(later.ok()) << later.error();
  EXPECT_EQ(t.read("pwm5/period"), "20000000");
}

// Tests that a channel directory without its attributes yet (udev still at work) is not exported a second
// time.
TEST(SysfsPwm, HalfCreatedChannelIsNotExportedAgain) {
  TempTree t;
  t.write("export", "");
  std::filesystem::create_directories(t.root() / "pwm4");
  auto pwm = SysfsPwm::open(t.root(), 4);
  ASSERT_FALSE(pwm.ok());
  EXPECT_EQ(t.read("export"), "");
}

// Tests that a root without an export file fails naming the file.
TEST(SysfsPwm, MissingRootFails) {
  TempTree t;
  auto pwm = SysfsPwm::open(t.root() / "nochip", 0);
  ASSERT_FALSE(pwm.ok());
  EXPECT_NE(pwm.error().find("nochip/export"), std::string::npos) << pwm.error();
}

}  // namespace
}  // namespace flotilla::hal::navio2
