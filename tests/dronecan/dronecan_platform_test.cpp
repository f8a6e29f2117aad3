#include "hal/dronecan/dronecan_platform.h"

#include <gtest/gtest.h>

#include <numbers>

#include "hal/dronecan/actuator_array_command.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/esc_status.h"
#include "tests/dronecan/dronecan_board_test.h"

namespace flotilla::hal::dronecan {
namespace {

class DroneCanPlatformTest : public testing::DroneCanBoardTest {
 protected:
  void make(CanDrive drive = CanDrive::kDifferential) {
    DroneCanConfig config;
    config.drive = drive;
    config.rudder_actuator_id = 7;
    auto p = DroneCanPlatform::create(config, frame(), boat_endpoint(), 0.0);
    ASSERT_TRUE(p.ok()) << p.error();
    boat = std::move(p).value();
    attach_peers([this](const EscRawCommand& c) { esc_seen = c; });
    esc->subscribe(ActuatorArrayCommand::kDataTypeId, ActuatorArrayCommand::kSignature,
                   [this](const Transfer& t) {
                     auto c = decode_actuator_array_command(t.payload);
                     if (c.ok()) rudder_seen = c.value();
                   });
  }
  // The GPS node publishes a 3D fix at the frame origin moving at (north, east) m/s; the boat senses at
  // now_s.
  void gps_fix(float vn, float ve, double now_s) {
    ASSERT_TRUE(gps->publish(fix_at_origin(vn, ve)).ok());
    boat->sense(now_s);
  }
  void listen(double now_s) { esc->spin(static_cast<uint64_t>(now_s * 1e6), 0); }

  std::unique_ptr<DroneCanPlatform> boat;
  std::optional<EscRawCommand> esc_seen;
  std::optional<ActuatorArrayCommand> rudder_seen;
};

// Tests that Fix2 gives the position (frame origin), the speed, and the heading from the velocity direction.
TEST_F(DroneCanPlatformTest, PoseFromFix2) {
  make();
  gps_fix(1.0f, 0.0f, 0.1);
  EXPECT_LT(boat->pose().position.norm(), 0.01);
  EXPECT_NEAR(boat->pose().speed_mps, 1.0, 1e-6);
  EXPECT_NEAR(boat->pose().heading_rad, std::numbers::pi / 2, 1e-6);
  EXPECT_EQ(boat->status(), kStatusOk);
}

// Tests that an idle boat streams zero setpoints for both thrusters.
TEST_F(DroneCanPlatformTest, StreamsNeutralWhenIdle) {
  make();
  boat->sense(0.1);
  listen(0.1);
  ASSERT_TRUE(esc_seen.has_value());
  EXPECT_EQ(esc_seen->cmd, (std::vector<int16_t>{0, 0}));
}

// Tests that a target to the left (north while heading east) speeds up the right thruster.
TEST_F(DroneCanPlatformTest, DifferentialTurnsLeftWithRightFaster) {
  make();
  gps_fix(0.0f, 1.0f, 0.1);
  ASSERT_EQ(boat->move_to(Position(0.0, 30.0, 0.0), 1.0), MoveStatus::kMoving);
  listen(0.1);
  ASSERT_TRUE(esc_seen.has_value());
  EXPECT_GT(esc_seen->cmd[1], esc_seen->cmd[0]);
  EXPECT_GE(esc_seen->cmd[0], 0);  // one-way ESCs: never a reverse setpoint
}

// Tests that thrust+rudder drive sends a RawCommand for the thruster and an ArrayCommand for the rudder.
TEST_F(DroneCanPlatformTest, ThrustRudderSendsArrayCommand) {
  make(CanDrive::kThrustRudder);
  gps_fix(0.0f, 1.0f, 0.1);
  ASSERT_EQ(boat->move_to(Position(0.0, 30.0, 0.0), 1.0), MoveStatus::kMoving);
  listen(0.1);
  ASSERT_TRUE(rudder_seen.has_value());
  ASSERT_EQ(rudder_seen->commands.size(), 1u);
  EXPECT_EQ(rudder_seen->commands[0].actuator_id, 7);
  EXPECT_GT(rudder_seen->commands[0].command_value, 0.0f);  // left turn, rudder_sign +1
  ASSERT_TRUE(esc_seen.has_value());
  EXPECT_GT(esc_seen->cmd[0], 0);
}

// Tests that without a fix move_to refuses and the setpoints stay zero.
TEST_F(DroneCanPlatformTest, NoFixIsAnError) {
  make();
  boat->sense(0.1);
  EXPECT_EQ(boat->move_to(Position(10.0, 0.0, 0.0), 1.0), MoveStatus::kError);
  EXPECT_EQ(boat->last_esc_command().cmd, (std::vector<int16_t>{0, 0}));
  EXPECT_TRUE(boat->status() & kStatusReducedSensing);
}

// Tests that a fix going stale mid-move zeroes the thrusters at the next sense.
TEST_F(DroneCanPlatformTest, StaleFixFailsSafe) {
  make();
  gps_fix(0.0f, 1.0f, 0.1);
  ASSERT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  EXPECT_GT(boat->last_esc_command().cmd[0], 0);
  boat->sense(2.5);  // fix from 0.1 s is older than dronecan.fix_timeout_s = 2 s
  EXPECT_EQ(boat->last_esc_command().cmd, (std::vector<int16_t>{0, 0}));
}

// Tests that esc.Status voltage drives the battery estimate.
TEST_F(DroneCanPlatformTest, BatteryFromEscStatus) {
  make();
  EXPECT_EQ(boat->battery_percent(), -1.0);
  EscStatus s;
  s.voltage_v = 15.0f;
  ASSERT_TRUE(esc->publish(s).ok());
  boat->sense(0.1);
  EXPECT_NEAR(boat->battery_percent(), 50.0, 1e-6);
}

// Tests that an interface going down mid-move is a failed status (not just reduced movement), moves are
// refused, and nothing more is sent on the lost transport.
TEST_F(DroneCanPlatformTest, InterfaceDownIsFailedAndCommandsNothing) {
  make();
  gps_fix(0.0f, 1.0f, 0.1);
  ASSERT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  link.down = true;
  boat->sense(0.2);
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_EQ(boat->lost_reason(), "write to 'loop0' failed: Network is down");
  const int attempts = link.send_attempts;
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kError);
  boat->stop();
  for (double t = 0.3; t < 2.0; t += 0.1) boat->sense(t);
  EXPECT_EQ(link.send_attempts, attempts) << "a lost transport is not written to";
}

// Tests that refused frames (TX queue full, as on bus-off) are reduced movement only, and clear by
// themselves.
TEST_F(DroneCanPlatformTest, RefusedFramesAreReducedMovementNotLost) {
  make();
  gps_fix(0.0f, 1.0f, 0.1);
  link.queue_full = true;
  boat->sense(0.2);
  EXPECT_TRUE(boat->status() & kStatusReducedMovement);
  EXPECT_FALSE(boat->status() & kStatusFailed);
  EXPECT_TRUE(boat->lost_reason().empty());
  link.queue_full = false;
  gps_fix(0.0f, 1.0f, 0.3);
  EXPECT_EQ(boat->status(), kStatusOk);
}

// Tests that identical left and right ESC indices are rejected by name.
TEST(DroneCanConfigTest, RejectsSameEscIndices) {
  DroneCanConfig c;
  c.right_esc = 0;
  EXPECT_EQ(validate_dronecan_config(c).message(), "dronecan.esc_indices left and right are both 0");
}

}  // namespace
}  // namespace flotilla::hal::dronecan
