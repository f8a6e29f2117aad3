// The Navio2 backend behind hal::ReopeningPlatform, as flotillad builds it for hal=navio2, on a sysfs-shaped
// temporary tree: the PWM chip (or the GPS spidev) is lost after a good start and comes back.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hal/navio2/navio2_platform.h"
#include "hal/reopening_platform.h"
#include "tests/navio2/fake_ublox_spi.h"
#include "tests/navio2/nav_pvt_sample.h"
#include "tests/navio2/navio2_board_test.h"

namespace flotilla::hal::navio2 {
namespace {

using testing::FakeUbloxSpi;

constexpr double kReopenS = 2.0;

class Navio2ReopenTest : public testing::Navio2BoardTest {
 protected:
  void SetUp() override {
    // The daemon's builder (daemon/platform_factory.cpp) with the spidev open replaced by a fake receiver.
    auto build = [this, f = frame()](double) -> Result<std::unique_ptr<Platform>> {
      using R = Result<std::unique_ptr<Platform>>;
      if (!spidev_present) return R::failure("open /dev/spidev0.0: No such file or directory");
      auto fake = std::make_unique<FakeUbloxSpi>();
      FakeUbloxSpi* raw = fake.get();
      auto p = Navio2Platform::create(config, f, std::move(fake));
      if (!p.ok()) return R::failure(p.error());
      spi = raw;
      ++builds;
      return std::unique_ptr<Platform>(std::move(p).value());
    };
    auto log = [this](ReopeningPlatform::LogLevel, const std::string& line) { lines.push_back(line); };
    boat = std::make_unique<ReopeningPlatform>("navio2", build, kReopenS, log);
  }

  void gps_fix(double ve, double now_s) {
    if (boat->built()) spi->queue(testing::nav_pvt_frame_at(kLat, kLon, 0.0, ve));
    boat->sense(now_s);
  }
  bool logged(const std::string& part) const {
    for (const auto& l : lines)
      if (l.find(part) != std::string::npos) return true;
    return false;
  }

  bool spidev_present = true;
  FakeUbloxSpi* spi = nullptr;  // owned by the current backend
  int builds = 0;
  std::vector<std::string> lines;
  std::unique_ptr<ReopeningPlatform> boat;
};

// Tests the whole cycle on the PWM tree: moving, the chip removed (failed at the next tick, moves refused,
// loss and reopen failures logged once each, no rebuild before navio2.reopen_s), the chip back unconfigured
// (rebuilt: period, neutral pulse, then enabled), and moving again.
TEST_F(Navio2ReopenTest, PwmChipRemovedAndRecreatedRecoversFully) {
  boat->sense(0.0);
  ASSERT_TRUE(boat->built());
  gps_fix(1.0, 0.05);
  ASSERT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  ASSERT_GT(std::stoll(pwm(0, "duty_cycle")), 1'000'000);

  std::filesystem::remove_all(t.root() / "pwmchip0");
  gps_fix(1.0, 0.1);
  EXPECT_FALSE(boat->built());
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kError);
  EXPECT_LT(boat->pose().position.norm(), 0.01) << "the last known pose is kept";
  EXPECT_TRUE(logged("hal=navio2: device lost: open " + (t.root() / "pwmchip0/pwm0/duty_cycle").string()));
  for (double now = 0.2; now < 6.0; now += 0.1) gps_fix(1.0, now);  // attempts at 2.1 and 4.1 fail
  EXPECT_EQ(builds, 1);
  EXPECT_EQ(boat->failures(), 2u);
  EXPECT_TRUE(logged("open " + (t.root() / "pwmchip0/export").string() + ": No such file or directory"));
  EXPECT_EQ(lines.size(), 3u) << "open, lost, reopen failure: one line each, not one per retry";

  shape_pwm_chip();
  for (double now = 6.0; now < 6.5 && !boat->built(); now += 0.1) gps_fix(1.0, now);
  ASSERT_TRUE(boat->built());
  EXPECT_EQ(builds, 2);
  EXPECT_EQ(pwm(0, "period"), "20000000");
  EXPECT_EQ(pwm(0, "duty_cycle"), "1000000");
  EXPECT_EQ(pwm(1, "duty_cycle"), "1500000");
  EXPECT_EQ(pwm(0, "enable"), "1");
  EXPECT_EQ(pwm(1, "enable"), "1");
  EXPECT_EQ(lines.back(), "hal=navio2: devices reopened after 2 failed attempts");

  gps_fix(1.0, 6.6);  // the first tick of a new backend polls an empty receiver; this one has a fix
  EXPECT_EQ(boat->status(), kStatusOk);
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  EXPECT_GT(std::stoll(pwm(0, "duty_cycle")), 1'000'000);
}

// Tests that a GPS spidev that fails and disappears is reopened with the PWM outputs left neutral meanwhile.
TEST_F(Navio2ReopenTest, SpidevLostIsReopenedWithNeutralOutputs) {
  boat->sense(0.0);
  gps_fix(1.0, 0.05);
  ASSERT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  ASSERT_GT(std::stoll(pwm(0, "duty_cycle")), 1'000'000);
  spi->fail = true;
  spidev_present = false;
  gps_fix(1.0, 0.1);
  EXPECT_FALSE(boat->built());
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_EQ(pwm(0, "duty_cycle"), "1000000") << "the lost backend's destructor wrote neutral";
  EXPECT_EQ(pwm(1, "duty_cycle"), "1500000");
  EXPECT_TRUE(logged("device lost: SPI transfer on fake: Input/output error"));
  for (double now = 0.2; now < 3.0; now += 0.1) gps_fix(1.0, now);
  EXPECT_FALSE(boat->built());
  EXPECT_TRUE(logged("open /dev/spidev0.0: No such file or directory"));
  spidev_present = true;
  for (double now = 3.0; now < 5.0 && !boat->built(); now += 0.1) gps_fix(1.0, now);
  ASSERT_TRUE(boat->built());
  gps_fix(1.0, 5.0);
  EXPECT_EQ(boat->status(), kStatusOk);
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
}

// Tests that a PWM export the kernel never completes does not hold the loop thread: the build attempt returns
// at once with the platform failed, and the boat comes up at a later attempt (navio2.reopen_s on) once the
// channel directory appears.
TEST_F(Navio2ReopenTest, UnfinishedPwmExportDoesNotBlockAndALaterAttemptSucceeds) {
  std::filesystem::remove_all(t.root() / "pwmchip0/pwm1");
  const auto start = std::chrono::steady_clock::now();
  boat->sense(0.0);
  // A behaviour bound, not a benchmark: the old code slept up to 1 s per channel here.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(50));
  EXPECT_FALSE(boat->built());
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_EQ(t.read("pwmchip0/export"), "1");
  EXPECT_TRUE(logged((t.root() / "pwmchip0/pwm1").string() + " did not appear after export (not ready yet)"));
  for (const char* f : {"period", "duty_cycle", "enable"}) t.write(std::string("pwmchip0/pwm1/") + f, "0\n");
  boat->sense(kReopenS - 0.1);
  EXPECT_FALSE(boat->built()) << "no attempt before navio2.reopen_s";
  boat->sense(kReopenS);
  ASSERT_TRUE(boat->built());
  EXPECT_EQ(pwm(1, "duty_cycle"), "1500000");
  EXPECT_EQ(pwm(1, "enable"), "1");
  EXPECT_EQ(lines.back(), "hal=navio2: devices open after 1 failed attempt");
}

}  // namespace
}  // namespace flotilla::hal::navio2
