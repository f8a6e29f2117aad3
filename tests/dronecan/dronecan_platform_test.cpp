#include "hal/dronecan/dronecan_platform.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "hal/dronecan/actuator_array_command.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/esc_status.h"
#include "hal/dronecan/node_status.h"
#include "tests/dronecan/dronecan_board_test.h"

namespace flotilla::hal::dronecan {
namespace {

class DroneCanPlatformTest : public testing::DroneCanBoardTest {
 protected:
  void make(CanDrive drive = CanDrive::kDifferential) {
    DroneCanConfig config;
    config.drive = drive;
    config.rudder_actuator_id = 7;
    make(config);
  }
  void make(const DroneCanConfig& config) {
    auto carry = std::make_shared<DroneCanCarryOver>();
    carry->log = [this](bool fault, const std::string& line) { log.push_back((fault ? "W " : "I ") + line); };
    auto p = DroneCanPlatform::create(config, frame(), boat_endpoint(), 0.0, carry);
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

  // `node` broadcasts a NodeStatus with `health` (mode operational).
  static void heartbeat(Node& node, uint8_t health) {
    NodeStatus status;
    status.health = health;
    ASSERT_TRUE(node.publish(status).ok());
  }
  // The ESC node sends esc.Status (the boat learns it as an ESC node) and a healthy heartbeat; the GPS node
  // a fix and a healthy heartbeat; the boat senses at 0.1 s with nothing wrong.
  void start_healthy() {
    EscStatus s;
    s.voltage_v = 15.0f;
    ASSERT_TRUE(esc->publish(s).ok());
    heartbeat(*esc, NodeStatus::kHealthOk);
    heartbeat(*gps, NodeStatus::kHealthOk);
    gps_fix(0.0f, 1.0f, 0.1);
    ASSERT_EQ(boat->status(), kStatusOk);
  }
  // Fixes every 0.1 s from `from_s` to `to_s`; the nodes in `beating` also send a heartbeat (health OK)
  // every 0.5 s.
  void run(double from_s, double to_s, const std::vector<Node*>& beating) {
    int n = 0;
    for (double t = from_s; t <= to_s + 1e-9; t += 0.1, ++n) {
      if (n % 5 == 0) {
        for (Node* node : beating) heartbeat(*node, NodeStatus::kHealthOk);
      }
      gps_fix(0.0f, 1.0f, t);
    }
  }

  std::vector<std::string> log;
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

// Tests that an ESC node silent for more than dronecan.node_timeout_s (3 s) raises reduced movement, not
// before, says why, logs it once, and clears when it is heard again.
TEST_F(DroneCanPlatformTest, SilentEscNodeIsReducedMovementUntilHeard) {
  make();
  start_healthy();
  run(0.2, 3.0, {gps.get()});  // the ESC was last heard at 0.1 s
  EXPECT_EQ(boat->status(), kStatusOk) << "2.9 s of silence is not offline yet";
  run(3.2, 3.2, {gps.get()});
  EXPECT_EQ(boat->status(), kStatusOk | kStatusReducedMovement);
  EXPECT_EQ(boat->node_problems(), "ESC node 121 offline (no NodeStatus for 3.1 s)");
  run(3.3, 3.5, {gps.get()});
  EXPECT_EQ(boat->node_health_stats().esc_node_faults, 1u);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0], "W ESC node 121 offline (no NodeStatus for 3.1 s): status reduced movement");
  run(3.6, 3.6, {gps.get(), esc.get()});
  EXPECT_EQ(boat->status(), kStatusOk);
  EXPECT_EQ(boat->node_problems(), "");
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[1], "I ESC node 121 usable again");
}

// Tests that an ESC node reporting health ERROR raises reduced movement at once, and OK clears it.
TEST_F(DroneCanPlatformTest, EscNodeInErrorIsReducedMovement) {
  make();
  start_healthy();
  heartbeat(*esc, NodeStatus::kHealthError);
  gps_fix(0.0f, 1.0f, 0.2);
  EXPECT_EQ(boat->status(), kStatusOk | kStatusReducedMovement);
  EXPECT_EQ(boat->node_problems(), "ESC node 121 health ERROR");
  heartbeat(*esc, NodeStatus::kHealthOk);
  gps_fix(0.0f, 1.0f, 0.3);
  EXPECT_EQ(boat->status(), kStatusOk);
}

// Tests that a GNSS node silent past the timeout raises reduced sensing even while its fixes still arrive,
// and leaves movement alone.
TEST_F(DroneCanPlatformTest, SilentGnssNodeIsReducedSensing) {
  make();
  start_healthy();
  run(0.2, 3.0, {esc.get()});
  EXPECT_EQ(boat->status(), kStatusOk);
  run(3.2, 3.2, {esc.get()});
  EXPECT_EQ(boat->status(), kStatusOk | kStatusReducedSensing);
  EXPECT_EQ(boat->node_problems(), "GNSS node 120 offline (no NodeStatus for 3.1 s)");
  EXPECT_EQ(boat->node_health_stats().gnss_node_faults, 1u);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0], "W GNSS node 120 offline (no NodeStatus for 3.1 s): status reduced sensing");
}

// Tests that a GNSS node reporting health CRITICAL raises reduced sensing.
TEST_F(DroneCanPlatformTest, GnssNodeCriticalIsReducedSensing) {
  make();
  start_healthy();
  heartbeat(*gps, NodeStatus::kHealthCritical);
  gps_fix(0.0f, 1.0f, 0.2);
  EXPECT_EQ(boat->status(), kStatusOk | kStatusReducedSensing);
  EXPECT_EQ(boat->node_problems(), "GNSS node 120 health CRITICAL");
}

// Tests that health WARNING on the ESC and the GNSS node raises nothing.
TEST_F(DroneCanPlatformTest, WarningHealthRaisesNothing) {
  make();
  start_healthy();
  heartbeat(*esc, NodeStatus::kHealthWarning);
  heartbeat(*gps, NodeStatus::kHealthWarning);
  gps_fix(0.0f, 1.0f, 0.2);
  EXPECT_EQ(boat->status(), kStatusOk);
  EXPECT_EQ(boat->node_problems(), "");
}

// Tests that an ESC node given in dronecan.esc_node_ids is watched from the start: one never heard is
// offline after the timeout, although it never sent esc.Status.
TEST_F(DroneCanPlatformTest, ConfiguredEscNodeNeverHeardIsOffline) {
  DroneCanConfig config;
  config.esc_node_ids = {122};
  make(config);
  heartbeat(*gps, NodeStatus::kHealthOk);
  gps_fix(0.0f, 1.0f, 0.1);
  EXPECT_EQ(boat->status(), kStatusOk);
  run(0.2, 3.2, {gps.get(), esc.get()});
  EXPECT_EQ(boat->status(), kStatusOk | kStatusReducedMovement);
  EXPECT_EQ(boat->node_problems(), "ESC node 122 offline (no NodeStatus for 3.2 s)");
}

// Tests that bad node-watch settings are rejected naming the key.
TEST(DroneCanConfigTest, RejectsBadNodeWatchSettings) {
  DroneCanConfig c;
  c.esc_node_ids = {121, 0};
  EXPECT_EQ(validate_dronecan_config(c).message(), "dronecan.esc_node_ids 0 out of range 1..127");
  c = DroneCanConfig{};
  c.gnss_node_id = 128;
  EXPECT_EQ(validate_dronecan_config(c).message(),
            "dronecan.gnss_node_id 128 out of range 0..127 (0 = learn)");
  c = DroneCanConfig{};
  c.node_timeout_s = 0.0;
  EXPECT_EQ(validate_dronecan_config(c).message(), "dronecan.node_timeout_s 0.000000 must be > 0");
}

// Tests that identical left and right ESC indices are rejected by name.
TEST(DroneCanConfigTest, RejectsSameEscIndices) {
  DroneCanConfig c;
  c.right_esc = 0;
  EXPECT_EQ(validate_dronecan_config(c).message(), "dronecan.esc_indices left and right are both 0");
}

}  // namespace
}  // namespace flotilla::hal::dronecan
