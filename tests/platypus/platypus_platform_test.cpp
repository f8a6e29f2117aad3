#include "hal/platypus/platypus_platform.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <nlohmann/json.hpp>

#include "tests/platypus/eboard_reports.h"
#include "tests/platypus/fake_eboard.h"
#include "tests/support/board_test.h"

namespace flotilla::hal::platypus {
namespace {

using testing::FakeEboard;
using testing::kGpsFixReport;

std::string compass(double deg) {
  return "{\"s5\":{\"type\":\"imu\",\"data\":\"" + std::to_string(deg) + "\"}}\n";
}

// The last JSON line the host wrote, parsed.
nlohmann::json last_line(const std::string& bytes) {
  const size_t end = bytes.rfind('\n');
  if (end == std::string::npos) return nlohmann::json();
  const size_t start = bytes.rfind('\n', end - 1);
  return nlohmann::json::parse(bytes.substr(start == std::string::npos ? 0 : start + 1, end - start - 1),
                               nullptr, false);
}

class PlatypusPlatformTest : public flotilla::testing::BoardTest<testing::kFixLat, testing::kFixLon> {
 protected:
  void make(LutraDrive drive = LutraDrive::kThrustRudder) {
    ASSERT_TRUE(board.ok());
    PlatypusConfig config;
    config.link.device = board.slave_path();
    config.drive = drive;
    auto p = PlatypusPlatform::create(config, frame());
    ASSERT_TRUE(p.ok()) << p.error();
    boat = std::move(p).value();
    boat->sense(0.0);  // opens the port
    (void)board.receive(50);
  }
  // The board reports a fix and a compass heading, then the loop senses at now_s.
  void board_reports(double compass_deg, double now_s) {
    ASSERT_TRUE(board.send(std::string(kGpsFixReport) + compass(compass_deg)));
    sense_until_lines(2, now_s);
  }
  // Senses at `now_s` until `n` more lines have arrived (the pty may deliver them a little later), up to 2 s.
  void sense_until_lines(uint64_t n, double now_s) {
    const uint64_t target = boat->link().stats().lines + n;
    for (int i = 0; i < 200 && boat->link().stats().lines < target; ++i) {
      boat->sense(now_s);
      if (boat->link().stats().lines < target) ::usleep(10'000);
    }
    ASSERT_GE(boat->link().stats().lines, target);
  }

  FakeEboard board;
  std::unique_ptr<PlatypusPlatform> boat;
};

// Tests that before any move the board receives a neutral command at every sense.
TEST_F(PlatypusPlatformTest, StreamsNeutralWhenIdle) {
  make();
  boat->sense(0.1);
  const auto j = last_line(board.receive(200));
  EXPECT_EQ(j["m0"]["v"], 0.0);
  EXPECT_EQ(j["s0"]["p"], 0.0);
}

// Tests that the pose comes from the fix (at the frame origin) and the compass (0 deg = north = +pi/2).
TEST_F(PlatypusPlatformTest, PoseFromGpsAndCompass) {
  make();
  board_reports(0.0, 0.2);
  EXPECT_LT(boat->pose().position.norm(), 0.01);
  EXPECT_NEAR(boat->pose().heading_rad, std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(boat->pose().speed_mps, 22.4 * 1852.0 / 3600.0, 1e-9);
  EXPECT_EQ(boat->status(), kStatusOk);
}

// Tests that a target straight ahead gives forward thrust and a nearly centred rudder.
TEST_F(PlatypusPlatformTest, DrivesTowardTarget) {
  make();
  board_reports(90.0, 0.2);  // facing east
  EXPECT_EQ(boat->move_to(Position(20.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  const auto j = last_line(board.receive(200));
  EXPECT_GT(j["m0"]["v"].get<double>(), 0.2);
  EXPECT_NEAR(j["s0"]["p"].get<double>(), 0.0, 0.05);
  EXPECT_TRUE(boat->status() & kStatusMoving);
}

// Tests that differential drive turns left (north target while facing east) with the right motor faster.
TEST_F(PlatypusPlatformTest, DifferentialTurnsWithRightMotorFaster) {
  make(LutraDrive::kDifferential);
  board_reports(90.0, 0.2);
  ASSERT_EQ(boat->move_to(Position(0.0, 20.0, 0.0), 1.0), MoveStatus::kMoving);
  const auto j = last_line(board.receive(200));
  EXPECT_GT(j["m1"]["v"].get<double>(), j["m0"]["v"].get<double>());
}

// Tests that arriving sends neutral and reports kArrived.
TEST_F(PlatypusPlatformTest, ArrivalCommandsNeutral) {
  make();
  board_reports(90.0, 0.2);
  EXPECT_EQ(boat->move_to(Position(0.5, 0.0, 0.0), 2.0), MoveStatus::kArrived);
  const auto j = last_line(board.receive(200));
  EXPECT_EQ(j["m0"]["v"], 0.0);
}

// Tests that without a fix move_to refuses, commands neutral and flags reduced sensing.
TEST_F(PlatypusPlatformTest, NoFixIsAnError) {
  make();
  ASSERT_TRUE(board.send(compass(90.0)));
  sense_until_lines(1, 0.2);
  EXPECT_EQ(boat->move_to(Position(20.0, 0.0, 0.0), 1.0), MoveStatus::kError);
  EXPECT_EQ(last_line(boat->last_command())["m0"]["v"], 0.0);
  EXPECT_TRUE(boat->status() & kStatusReducedSensing);
}

// Tests that a board gone silent mid-move fails safe: neutral command, kError, status failed.
TEST_F(PlatypusPlatformTest, SilentBoardFailsSafe) {
  make();
  board_reports(90.0, 0.2);
  ASSERT_EQ(boat->move_to(Position(20.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  boat->sense(3.5);  // no reports for 3.3 s > platypus.silent_after_s = 3 s
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_EQ(last_line(boat->last_command())["m0"]["v"], 0.0);
  EXPECT_EQ(boat->move_to(Position(20.0, 0.0, 0.0), 1.0), MoveStatus::kError);
}

// Tests that the battery voltage maps linearly onto the configured empty..full range.
TEST_F(PlatypusPlatformTest, BatteryPercentFromVoltage) {
  make();
  EXPECT_EQ(boat->battery_percent(), -1.0);
  ASSERT_TRUE(board.send("{\"s4\":{\"type\":\"battery\",\"data\":\"15.000 0.0 0\"}}\n"));
  sense_until_lines(1, 0.2);
  EXPECT_NEAR(boat->battery_percent(), 50.0, 1e-9);
}

// Tests that a bad config value is rejected naming the key.
TEST(PlatypusConfigTest, RejectsBadRudderSign) {
  PlatypusConfig c;
  c.rudder_sign = 0.5;
  EXPECT_EQ(validate_platypus_config(c).message(), "platypus.rudder_sign 0.500000 must be 1 or -1");
}

}  // namespace
}  // namespace flotilla::hal::platypus
