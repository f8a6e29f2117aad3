#include "hal/navio2/navio2_platform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "tests/navio2/fake_ublox_spi.h"
#include "tests/navio2/nav_pvt_sample.h"
#include "tests/navio2/navio2_board_test.h"

namespace flotilla::hal::navio2 {
namespace {

using testing::FakeUbloxSpi;

class Navio2PlatformTest : public testing::Navio2BoardTest {
 protected:
  void make() {
    auto fake = std::make_unique<FakeUbloxSpi>();
    spi = fake.get();
    auto p = Navio2Platform::create(config, frame(), std::move(fake));
    ASSERT_TRUE(p.ok()) << p.error();
    boat = std::move(p).value();
  }
  void gps_fix(double vn, double ve, double now_s) {
    spi->queue(testing::nav_pvt_frame_at(kLat, kLon, vn, ve));
    boat->sense(now_s);
  }
  std::string duty(int ch) const { return pwm(ch, "duty_cycle"); }

  FakeUbloxSpi* spi = nullptr;  // owned by boat
  std::unique_ptr<Navio2Platform> boat;
};

// Tests that create writes neutral pulses (ESC off, rudder centred) before enabling, and enables NAV-PVT.
TEST_F(Navio2PlatformTest, CreateWritesNeutralThenEnables) {
  make();
  EXPECT_EQ(duty(0), "1000000");
  EXPECT_EQ(duty(1), "1500000");
  EXPECT_EQ(t.read("pwmchip0/pwm0/enable"), "1");
  EXPECT_EQ(t.read("pwmchip0/pwm0/period"), "20000000");
  EXPECT_EQ(spi->received, encode_cfg_msg_rate(kUbxClassNav, kUbxIdNavPvt, 1));
}

// Tests that NAV-PVT gives the position and the heading from the velocity direction.
TEST_F(Navio2PlatformTest, PoseFromNavPvt) {
  make();
  gps_fix(1.0, 1.0, 0.1);
  EXPECT_LT(boat->pose().position.norm(), 0.01);
  EXPECT_NEAR(boat->pose().heading_rad, std::numbers::pi / 4, 1e-6);
  EXPECT_NEAR(boat->pose().speed_mps, std::sqrt(2.0), 1e-6);
  EXPECT_EQ(boat->status(), kStatusOk);
}

// Tests that a target ahead opens the throttle and keeps the rudder near centre.
TEST_F(Navio2PlatformTest, DrivesTowardTarget) {
  make();
  gps_fix(0.0, 1.0, 0.1);  // heading east
  ASSERT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  EXPECT_GT(boat->thrust_pulse_us(), 1200.0);
  EXPECT_NEAR(boat->rudder_pulse_us(), 1500.0, 20.0);
  EXPECT_EQ(duty(0), std::to_string(std::llround(boat->thrust_pulse_us() * 1000.0)));
}

// Tests that without a fix move_to refuses and the outputs stay neutral.
TEST_F(Navio2PlatformTest, NoFixIsAnError) {
  make();
  boat->sense(0.1);
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kError);
  EXPECT_EQ(duty(0), "1000000");
  EXPECT_TRUE(boat->status() & kStatusReducedSensing);
}

// Tests that a fix going stale mid-move cuts the throttle at the next sense.
TEST_F(Navio2PlatformTest, StaleFixFailsSafe) {
  make();
  gps_fix(0.0, 1.0, 0.1);
  ASSERT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  boat->sense(2.5);
  EXPECT_EQ(duty(0), "1000000");
  EXPECT_EQ(duty(1), "1500000");
}

// Tests that the battery estimate comes from the power-module ADC channel (1 V * 11.3 on 3S).
TEST_F(Navio2PlatformTest, BatteryFromAdc) {
  make();
  boat->sense(0.1);
  EXPECT_NEAR(boat->battery_percent(), (11.3 / 3 - 3.3) / 0.9 * 100.0, 1e-9);
}

// Tests that destroying the platform leaves neutral pulses on the outputs.
TEST_F(Navio2PlatformTest, DestructorWritesNeutral) {
  make();
  gps_fix(0.0, 1.0, 0.1);
  ASSERT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  boat.reset();
  EXPECT_EQ(duty(0), "1000000");
}

// Tests that the current pulses are rewritten at every sense, so outputs are refreshed while idle.
TEST_F(Navio2PlatformTest, SenseRewritesPulsesWhileIdle) {
  make();
  t.write("pwmchip0/pwm0/duty_cycle", "0");
  boat->sense(0.1);
  EXPECT_EQ(duty(0), "1000000");
  EXPECT_EQ(duty(1), "1500000");
}

// Tests that a PWM chip removed after a good start makes the platform lost at the next sense while idle:
// failed status, the reason names the file, and moves are refused.
TEST_F(Navio2PlatformTest, RemovedPwmChipIsLost) {
  make();
  gps_fix(0.0, 1.0, 0.1);
  ASSERT_EQ(boat->status(), kStatusOk);
  std::filesystem::remove_all(t.root() / "pwmchip0");
  boat->sense(0.2);
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_NE(boat->lost_reason().find("pwmchip0/pwm0/duty_cycle: No such file or directory"),
            std::string::npos)
      << boat->lost_reason();
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kError);
}

// Tests that a failing GPS SPI transfer makes the platform lost, naming the transfer error.
TEST_F(Navio2PlatformTest, FailingSpiIsLost) {
  make();
  EXPECT_TRUE(boat->lost_reason().empty());
  spi->fail = true;
  boat->sense(0.1);
  EXPECT_EQ(boat->lost_reason(), "SPI transfer on fake: Input/output error");
  EXPECT_EQ(boat->status(), kStatusFailed);
}

// Tests that an unreadable ADC is reduced sensing (battery unknown), not a loss, and recovers by itself.
TEST_F(Navio2PlatformTest, RemovedAdcIsReducedSensingUntilBack) {
  make();
  gps_fix(0.0, 1.0, 0.1);
  ASSERT_EQ(boat->status(), kStatusOk);
  std::filesystem::remove_all(t.root() / "adc");
  gps_fix(0.0, 1.0, 1.2);
  EXPECT_EQ(boat->status(), kStatusOk | kStatusReducedSensing);
  EXPECT_EQ(boat->battery_percent(), -1.0);
  EXPECT_TRUE(boat->lost_reason().empty());
  t.write("adc/ch2", "1000\n");
  t.write("adc/ch3", "0\n");
  gps_fix(0.0, 1.0, 2.3);
  EXPECT_EQ(boat->status(), kStatusOk);
  EXPECT_GT(boat->battery_percent(), 0.0);
}

// Tests that a missing PWM chip fails create, naming the file.
TEST_F(Navio2PlatformTest, MissingPwmChipFails) {
  config.pwm_root = t.root() / "nochip";
  auto p = Navio2Platform::create(config, frame(), std::make_unique<FakeUbloxSpi>());
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().find("nochip/export"), std::string::npos) << p.error();
}

// Tests that thrust and rudder on the same channel are rejected by name.
TEST(Navio2ConfigTest, RejectsSharedChannel) {
  Navio2Config c;
  c.rudder_channel = 0;
  EXPECT_EQ(validate_navio2_config(c).message(), "navio2.rudder_channel 0 equals navio2.thrust_channel");
}

}  // namespace
}  // namespace flotilla::hal::navio2
