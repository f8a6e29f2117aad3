// A CAN interface lost after a good start, on a real kernel (scripts/vmtest): vcan0 taken down and up, or
// deleted and re-created (a new ifindex, as when a USB adapter is replugged). The transport must notice it,
// the DroneCAN backend report failed, and hal::ReopeningPlatform rebuild it through DroneCanPlatform::open,
// the builder flotillad uses for hal=dronecan. Skips with a message without SocketCAN or vcan0.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hal/dronecan/dronecan_platform.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/gnss_fix2.h"
#include "hal/dronecan/node.h"
#include "hal/dronecan/socketcan_transport.h"
#include "hal/reopening_platform.h"
#include "kb/unique_fd.h"
#include "tests/dronecan/vcan.h"

namespace flotilla::hal::dronecan {
namespace {

using testing::kInterface;

void run(const std::string& command) {
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// Leaves vcan0 present and up for the next test, whatever this one did to it.
struct RestoreVcan {
  ~RestoreVcan() {
    if (::if_nametoindex(kInterface) == 0) (void)std::system("ip link add dev vcan0 type vcan");
    (void)std::system("ip link set vcan0 up");
  }
};

CanFrame any_frame() {
  CanFrame f;
  f.id = 0x1000155;
  f.length = 1;
  return f;
}

// Tests that opening a down interface fails naming it, rather than giving a socket whose sends all fail.
TEST(CanLossVm, OpenRefusesDownInterface) {
  REQUIRE_VCAN();
  RestoreVcan restore;
  run("ip link set vcan0 down");
  auto t = SocketCanTransport::open(kInterface);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error(), "CAN interface 'vcan0' is down (ip link set vcan0 up)");
  run("ip link set vcan0 up");
  EXPECT_TRUE(SocketCanTransport::open(kInterface).ok());
}

// Tests that an idle transport notices the interface going down from the error the kernel queues on the
// socket (ENETDOWN), stays lost after the interface is up again, and sends nothing once lost.
TEST(CanLossVm, IdleTransportLostWhenInterfaceGoesDown) {
  REQUIRE_VCAN();
  RestoreVcan restore;
  auto t = SocketCanTransport::open(kInterface);
  ASSERT_TRUE(t.ok()) << t.error();
  auto& tx = *t.value();
  EXPECT_FALSE(tx.receive(0).has_value());
  EXPECT_TRUE(tx.lost_reason().empty());
  run("ip link set vcan0 down");
  EXPECT_FALSE(tx.receive(0).has_value());
  EXPECT_EQ(tx.lost_reason(), "read from 'vcan0' failed: Network is down");
  run("ip link set vcan0 up");
  const Status s = tx.send(any_frame());
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(), tx.lost_reason());
  EXPECT_EQ(tx.stats().frames_sent, 0u);
}

// Tests that a send on an interface taken down makes the transport lost (not just a refused frame).
TEST(CanLossVm, SendOnDownInterfaceIsLost) {
  REQUIRE_VCAN();
  RestoreVcan restore;
  auto t = SocketCanTransport::open(kInterface);
  ASSERT_TRUE(t.ok()) << t.error();
  ASSERT_TRUE(t.value()->send(any_frame()).ok());
  run("ip link set vcan0 down");
  (void)t.value()->send(any_frame());
  EXPECT_NE(t.value()->lost_reason().find("'vcan0' failed: Network is down"), std::string::npos)
      << t.value()->lost_reason();
}

// Tests that a deleted interface makes the transport lost (the socket is left bound to a dead ifindex), and
// that a transport opened on the re-created interface works.
TEST(CanLossVm, DeletedInterfaceIsLostAndReopenable) {
  REQUIRE_VCAN();
  RestoreVcan restore;
  auto t = SocketCanTransport::open(kInterface);
  ASSERT_TRUE(t.ok()) << t.error();
  run("ip link delete vcan0");
  (void)t.value()->receive(0);
  (void)t.value()->send(any_frame());
  EXPECT_FALSE(t.value()->lost_reason().empty());
  auto missing = SocketCanTransport::open(kInterface);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("not found"), std::string::npos) << missing.error();
  run("ip link add dev vcan0 type vcan && ip link set vcan0 up");
  auto again = SocketCanTransport::open(kInterface);
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_TRUE(again.value()->send(any_frame()).ok());
}

// The boat as flotillad builds it, with a GPS node and an ESC node on sockets of their own.
class PlatformLossVm : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_VCAN();
    restore.emplace();
    auto f = EnuFrame::create(GeoPoint{47.443321, -122.298765, 0.0});
    ASSERT_TRUE(f.ok());
    frame = std::make_unique<EnuFrame>(f.value());
    auto build = [this](double now_s) -> Result<std::unique_ptr<Platform>> {
      auto p = DroneCanPlatform::open(DroneCanConfig{}, *frame, kInterface, now_s);
      if (!p.ok()) return Result<std::unique_ptr<Platform>>::failure(p.error());
      return std::unique_ptr<Platform>(std::move(p).value());
    };
    auto log = [this](ReopeningPlatform::LogLevel, const std::string& line) { lines.push_back(line); };
    boat = std::make_unique<ReopeningPlatform>("dronecan", build, /*reopen_s=*/0.5, log);
    open_peers();
  }
  // The peers' sockets are lost with the interface too; the test reopens them like a real node would.
  void open_peers() {
    gps.reset();
    esc.reset();
    auto g = SocketCanTransport::open(kInterface);
    auto e = SocketCanTransport::open(kInterface);
    ASSERT_TRUE(g.ok() && e.ok());
    gps_bus = std::move(g).value();
    esc_bus = std::move(e).value();
    gps = Node::create(*gps_bus, 122, 0).value();
    esc = Node::create(*esc_bus, 123, 0).value();
    esc->subscribe(EscRawCommand::kDataTypeId, EscRawCommand::kSignature, [this](const Transfer& t) {
      auto c = decode_esc_raw_command(t.payload);
      if (c.ok()) seen = c.value();
    });
  }
  // A fix moving east, a boat tick, and the ESC node's view of what was commanded.
  void tick(double now_s) {
    GnssFix2 fix;
    fix.latitude_deg_1e8 = 4744332100;
    fix.longitude_deg_1e8 = -12229876500;
    fix.ned_velocity_mps = {0.0f, 1.0f, 0.0f};
    fix.status = GnssFix2::k3dFix;
    (void)gps->publish(fix);
    ::usleep(5000);
    boat->sense(now_s);
    seen.reset();
    for (int i = 0; i < 10 && !seen; ++i) esc->spin(static_cast<uint64_t>(now_s * 1e6), 5);
  }
  void expect_moving_again(double now_s) {
    ASSERT_TRUE(boat->built()) << boat->reason();
    tick(now_s);
    EXPECT_EQ(boat->status(), kStatusOk);
    EXPECT_EQ(boat->move_to(Position(20.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
    tick(now_s + 0.1);
    ASSERT_TRUE(seen.has_value()) << "RawCommand on the bus again";
    EXPECT_GT(seen->cmd[0] + seen->cmd[1], 0);
  }

  std::optional<RestoreVcan> restore;  // only where vcan0 exists: never runs ip on the build machine
  std::unique_ptr<EnuFrame> frame;
  std::unique_ptr<ReopeningPlatform> boat;
  std::unique_ptr<SocketCanTransport> gps_bus, esc_bus;
  std::unique_ptr<Node> gps, esc;
  std::optional<EscRawCommand> seen;
  std::vector<std::string> lines;
};

// Tests the whole cycle with `ip link set vcan0 down/up`: moving, failed while down (moves refused, nothing
// on the bus, reopen attempts refused as "down"), rebuilt once up, moving again.
TEST_F(PlatformLossVm, InterfaceDownAndUpRecoversFully) {
  tick(0.0);
  tick(0.1);
  ASSERT_EQ(boat->status(), kStatusOk);
  ASSERT_EQ(boat->move_to(Position(20.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  tick(0.2);
  ASSERT_TRUE(seen.has_value());

  run("ip link set vcan0 down");
  boat->sense(0.3);
  EXPECT_FALSE(boat->built());
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_EQ(boat->move_to(Position(20.0, 0.0, 0.0), 1.0), MoveStatus::kError);
  EXPECT_NE(boat->reason().find("device lost:"), std::string::npos) << boat->reason();
  boat->sense(0.9);
  EXPECT_EQ(boat->reason(), "CAN interface 'vcan0' is down (ip link set vcan0 up)");

  run("ip link set vcan0 up");
  open_peers();
  boat->sense(1.5);
  expect_moving_again(1.6);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines.back(), "hal=dronecan: devices reopened after 1 failed attempt");
}

// Tests the whole cycle with the interface deleted and re-created under the same name (new ifindex).
TEST_F(PlatformLossVm, InterfaceDeletedAndRecreatedRecoversFully) {
  tick(0.0);
  tick(0.1);
  ASSERT_EQ(boat->status(), kStatusOk);

  run("ip link delete vcan0");
  boat->sense(0.2);
  EXPECT_FALSE(boat->built());
  EXPECT_EQ(boat->status(), kStatusFailed);
  boat->sense(0.8);
  EXPECT_NE(boat->reason().find("'vcan0' not found"), std::string::npos) << boat->reason();

  run("ip link add dev vcan0 type vcan && ip link set vcan0 up");
  open_peers();
  boat->sense(1.4);
  expect_moving_again(1.5);
}

}  // namespace
}  // namespace flotilla::hal::dronecan
