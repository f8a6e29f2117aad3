// The DroneCAN backend behind hal::ReopeningPlatform, as flotillad builds it for hal=dronecan, on the
// in-process bus: the interface goes down after a good start (the transport is lost) and comes back.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "hal/dronecan/dronecan_platform.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/node_status.h"
#include "hal/dronecan/transfer.h"
#include "hal/reopening_platform.h"
#include "tests/dronecan/dronecan_board_test.h"

namespace flotilla::hal::dronecan {
namespace {

class DroneCanReopenTest : public testing::DroneCanBoardTest {
 protected:
  void SetUp() override {
    // The daemon's builder (daemon/platform_factory.cpp) with SocketCanTransport::open replaced by an
    // endpoint on the in-process bus; like open(), it refuses a down interface.
    auto build = [this, f = frame()](double now_s) -> Result<std::unique_ptr<Platform>> {
      using R = Result<std::unique_ptr<Platform>>;
      if (link.down) return R::failure("CAN interface 'loop0' is down (ip link set loop0 up)");
      auto p = DroneCanPlatform::create(DroneCanConfig{}, f, boat_endpoint(), now_s, carry);
      if (!p.ok()) return R::failure(p.error());
      return std::unique_ptr<Platform>(std::move(p).value());
    };
    auto log = [this](ReopeningPlatform::LogLevel, const std::string& line) { lines.push_back(line); };
    boat = std::make_unique<ReopeningPlatform>("dronecan", build, /*reopen_s=*/2.0, log);
    attach_peers([this](const EscRawCommand& c) { commands.push_back(c); });
    esc->subscribe(NodeStatus::kDataTypeId, NodeStatus::kSignature, [this](const Transfer& t) {
      ++heartbeats;
      auto status = decode_node_status(t.payload);
      if (status.ok()) uptimes.push_back(status.value().uptime_sec);
    });
    esc->subscribe(EscRawCommand::kDataTypeId, EscRawCommand::kSignature, [this](const Transfer& t) {
      auto c = decode_esc_raw_command(t.payload);
      if (c.ok()) commands.push_back(c.value());
      command_transfer_ids.push_back(t.transfer_id);
    });
  }
  // One loop tick: the GPS publishes a fix moving east at 1 m/s (and its heartbeat), the boat senses, the ESC
  // node listens (and sends its heartbeat).
  void tick(double now_s) {
    if (!link.down) {
      ASSERT_TRUE(gps->publish(fix_at_origin(0.0f, 1.0f)).ok());
      gps->spin(static_cast<uint64_t>(now_s * 1e6), 0);  // its NodeStatus at 1 Hz
    }
    boat->sense(now_s);
    esc->spin(static_cast<uint64_t>(now_s * 1e6), 0);
  }

  // What daemon/platform_factory.cpp keeps across rebuilds.
  std::shared_ptr<DroneCanCarryOver> carry = std::make_shared<DroneCanCarryOver>();
  std::unique_ptr<ReopeningPlatform> boat;
  std::vector<EscRawCommand> commands;
  std::vector<uint8_t> command_transfer_ids;  // of each RawCommand the ESC node received
  int heartbeats = 0;
  std::vector<uint32_t> uptimes;  // of each of the boat's NodeStatus the ESC node received
  std::vector<std::string> lines;
};

// Tests the whole cycle: moving; the interface down (failed, not reduced movement; moves refused; nothing
// sent; loss and reopen failure logged once each); the interface up again (a new node after
// dronecan.reopen_s, NodeStatus and RawCommand on the bus again, moving again).
TEST_F(DroneCanReopenTest, InterfaceDownAndUpRecoversFully) {
  tick(0.0);
  tick(0.1);
  ASSERT_EQ(boat->status(), kStatusOk);
  ASSERT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  tick(0.2);
  ASSERT_FALSE(commands.empty());
  EXPECT_GT(commands.back().cmd[0], 0);

  link.down = true;
  tick(0.3);
  EXPECT_FALSE(boat->built());
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kError);
  const int attempts = link.send_attempts;
  for (double now = 0.4; now < 5.0; now += 0.1) tick(now);
  EXPECT_EQ(link.send_attempts, attempts) << "nothing is commanded while the interface is down";
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1],
            "hal=dronecan: device lost: write to 'loop0' failed: Network is down (status failed; reopening "
            "every 2 s)");
  EXPECT_EQ(
      lines[2],
      "hal=dronecan: CAN interface 'loop0' is down (ip link set loop0 up) (status failed; reopening every "
      "2 s)");

  link.down = false;
  commands.clear();
  const int heartbeats_before = heartbeats;
  for (double now = 5.0; now < 7.0 && !boat->built(); now += 0.1) tick(now);
  ASSERT_TRUE(boat->built());
  EXPECT_EQ(lines.back(), "hal=dronecan: devices reopened after 2 failed attempts");
  EXPECT_GT(heartbeats, heartbeats_before) << "the new node publishes NodeStatus at once";
  ASSERT_FALSE(commands.empty());
  EXPECT_EQ(commands.back().cmd, (std::vector<int16_t>{0, 0})) << "a new backend starts neutral";
  const double now = 6.5;
  tick(now);
  EXPECT_EQ(boat->status(), kStatusOk);
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  tick(now + 0.1);
  EXPECT_GT(commands.back().cmd[0], 0);
}

// Tests that the rebuilt node continues the old one: its NodeStatus uptime counts from the first build (not 0
// again, which peers would take for a reboot) and its RawCommand transfer ids go on from the last ones sent
// (not 0 again, which the ESC could drop as duplicates).
TEST_F(DroneCanReopenTest, RebuildContinuesUptimeAndTransferIds) {
  for (double now = 0.0; now < 1.6; now += 0.1) tick(now);  // NodeStatus at 0 s and 1 s
  ASSERT_FALSE(uptimes.empty());
  EXPECT_EQ(uptimes.back(), 1u);
  ASSERT_FALSE(command_transfer_ids.empty());
  const uint8_t last_tid_before = command_transfer_ids.back();
  EXPECT_EQ(last_tid_before, command_transfer_ids.size() - 1) << "one RawCommand per tick from id 0";

  link.down = true;
  for (double now = 1.6; now < 5.0; now += 0.1) tick(now);
  ASSERT_FALSE(boat->built());
  link.down = false;
  uptimes.clear();
  command_transfer_ids.clear();
  for (double now = 5.0; now < 7.0 && !boat->built(); now += 0.1) tick(now);
  ASSERT_TRUE(boat->built());
  ASSERT_FALSE(uptimes.empty());
  EXPECT_GE(uptimes.front(), 5u) << "uptime counts from the first build at 0 s";
  ASSERT_FALSE(command_transfer_ids.empty());
  // The one RawCommand refused when the link went down used up one id, so the next delivered is +2.
  EXPECT_EQ(command_transfer_ids.front(), (last_tid_before + 2) % kTransferIdModulo);
}

}  // namespace
}  // namespace flotilla::hal::dronecan
