// SocketCAN tests that need a kernel with vcan: multi-frame DroneCAN transfers over real sockets, the
// DroneCanPlatform on a real interface, and what bus errors vcan can show. Run by scripts/vmtest inside a VM;
// on a kernel without SocketCAN or vcan0 they skip with a message.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "hal/dronecan/dronecan_platform.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/gnss_fix2.h"
#include "hal/dronecan/node.h"
#include "hal/dronecan/node_status.h"
#include "hal/dronecan/socketcan_transport.h"
#include "kb/unique_fd.h"
#include "tests/dronecan/vcan.h"

namespace flotilla::hal::dronecan {
namespace {

using testing::kInterface;

std::unique_ptr<SocketCanTransport> open_vcan(const std::vector<CanFilter>& filters = {}) {
  auto t = SocketCanTransport::open(kInterface, filters);
  EXPECT_TRUE(t.ok()) << t.error();
  return t.ok() ? std::move(t).value() : nullptr;
}

// A Fix2 with covariance and ECEF fields: well over 7 bytes, so it travels as a multi-frame transfer.
GnssFix2 big_fix() {
  GnssFix2 fix;
  fix.latitude_deg_1e8 = 4744332100;
  fix.longitude_deg_1e8 = -12229876500;
  fix.height_ellipsoid_mm = 12345;
  fix.ned_velocity_mps = {1.0f, -0.5f, 0.0f};
  fix.sats_used = 11;
  fix.status = GnssFix2::k3dFix;
  fix.covariance = std::vector<float>(6, 0.25f);
  fix.pdop = 1.5f;
  fix.ecef = EcefPositionVelocity{
      {0.5f, -1.0f, 0.25f}, {-2'301'234'567LL, -3'612'345'678LL, 4'678'901'234LL}, {1.0f}};
  return fix;
}

// Tests that a multi-frame Fix2 transfer crosses the kernel intact: split, sent frame by frame on vcan0,
// reassembled with its CRC checked by the receiving node.
TEST(SocketCanVm, MultiFrameTransferRoundTrips) {
  REQUIRE_VCAN();
  auto tx_bus = open_vcan();
  auto rx_bus = open_vcan();
  ASSERT_TRUE(tx_bus && rx_bus);
  auto sender = Node::create(*tx_bus, 120, 0);
  auto receiver = Node::create(*rx_bus, 121, 0);
  ASSERT_TRUE(sender.ok() && receiver.ok());
  std::vector<GnssFix2> got;
  receiver.value()->subscribe(GnssFix2::kDataTypeId, GnssFix2::kSignature, [&](const Transfer& t) {
    auto f = decode_gnss_fix2(t.payload);
    ASSERT_TRUE(f.ok()) << f.error();
    got.push_back(f.value());
  });
  const GnssFix2 fix = big_fix();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(sender.value()->publish(fix).ok());
  EXPECT_GT(tx_bus->stats().frames_sent, 6u) << "expected several frames per transfer";
  for (int i = 0; i < 50 && got.size() < 3; ++i) receiver.value()->spin(1000, 20);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], fix);
  EXPECT_EQ(receiver.value()->rx_stats().crc_errors, 0u);
}

// Tests that a kernel filter on the data type id lets one node see only NodeStatus while another sees all.
TEST(SocketCanVm, KernelFilterSelectsDataType) {
  REQUIRE_VCAN();
  auto tx_bus = open_vcan();
  auto all = open_vcan();
  auto status_only = open_vcan({CanFilter{uint32_t{NodeStatus::kDataTypeId} << 8, 0xFFFFu << 8}});
  ASSERT_TRUE(tx_bus && all && status_only);
  auto sender = Node::create(*tx_bus, 120, 0);
  ASSERT_TRUE(sender.ok());
  EscRawCommand cmd;
  cmd.cmd = {100, 200};
  ASSERT_TRUE(sender.value()->publish(cmd).ok());
  NodeStatus st;
  ASSERT_TRUE(sender.value()->publish(st).ok());
  int all_frames = 0;
  while (all->receive(50)) ++all_frames;
  EXPECT_EQ(all_frames, 2);
  auto first = status_only->receive(50);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ((first->id >> 8) & 0xFFFFu, NodeStatus::kDataTypeId);
  EXPECT_FALSE(status_only->receive(20).has_value());
}

// Tests that the DroneCanPlatform on a real interface takes its position from a Fix2 published by another
// node and streams RawCommand that a third node decodes.
TEST(SocketCanVm, PlatformSeesFixAndStreamsCommands) {
  REQUIRE_VCAN();
  auto gps_bus = open_vcan();
  auto esc_bus = open_vcan();
  ASSERT_TRUE(gps_bus && esc_bus);
  auto frame = EnuFrame::create(GeoPoint{47.443321, -122.298765, 0.0});
  ASSERT_TRUE(frame.ok());
  auto boat = DroneCanPlatform::create(DroneCanConfig{}, frame.value(), open_vcan(), 0.0);
  ASSERT_TRUE(boat.ok()) << boat.error();
  auto gps = Node::create(*gps_bus, 122, 0);
  auto esc = Node::create(*esc_bus, 123, 0);
  ASSERT_TRUE(gps.ok() && esc.ok());
  std::optional<EscRawCommand> seen;
  esc.value()->subscribe(EscRawCommand::kDataTypeId, EscRawCommand::kSignature, [&](const Transfer& t) {
    auto c = decode_esc_raw_command(t.payload);
    if (c.ok()) seen = c.value();
  });
  ASSERT_TRUE(gps.value()->publish(big_fix()).ok());
  ::usleep(20000);
  boat.value()->sense(0.1);
  EXPECT_LT(boat.value()->pose().position.head<2>().norm(), 0.05);
  EXPECT_EQ(boat.value()->move_to(Position(20.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  boat.value()->sense(0.2);
  for (int i = 0; i < 20 && !seen; ++i) esc.value()->spin(200000, 20);
  ASSERT_TRUE(seen.has_value());
  ASSERT_GE(seen->cmd.size(), 2u);
  EXPECT_GT(seen->cmd[0] + seen->cmd[1], 0) << "a move ahead commands forward thrust";
}

// Tests what bus errors vcan can show: the error filter is accepted (a real controller would then deliver
// bus-off, error-passive and ACK errors as CAN_ERR_FLAG frames), vcan itself never produces them, and an
// error-class frame written by hand is refused by vcan's data path or not delivered as data by
// SocketCanTransport.
TEST(SocketCanVm, ErrorFramesConfigurableButVcanShowsNone) {
  REQUIRE_VCAN();
  UniqueFd fd(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW));
  ASSERT_GE(fd.get(), 0);
  const can_err_mask_t mask = CAN_ERR_TX_TIMEOUT | CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_ACK | CAN_ERR_PROT;
  ASSERT_EQ(::setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof mask), 0)
      << std::strerror(errno);
  can_err_mask_t back = 0;
  socklen_t len = sizeof back;
  ASSERT_EQ(::getsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &back, &len), 0);
  EXPECT_EQ(back, mask);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(::if_nametoindex(kInterface));
  ASSERT_EQ(::bind(fd.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);

  // Traffic on a healthy vcan produces data frames only.
  auto tx = open_vcan();
  ASSERT_TRUE(tx);
  CanFrame f;
  f.id = (16u << 24) | (341u << 8) | 7u;
  f.length = 8;
  ASSERT_TRUE(tx->send(f).ok());
  pollfd p{fd.get(), POLLIN, 0};
  int error_frames = 0, data_frames = 0;
  while (::poll(&p, 1, 50) > 0) {
    can_frame k{};
    if (::read(fd.get(), &k, sizeof k) != static_cast<ssize_t>(sizeof k)) break;
    (k.can_id & CAN_ERR_FLAG) ? ++error_frames : ++data_frames;
  }
  EXPECT_EQ(data_frames, 1);
  EXPECT_EQ(error_frames, 0) << "vcan has no controller, so it reports no bus errors";

  // A hand-made error frame: either vcan refuses it or SocketCanTransport discards it (never a data frame).
  auto rx = open_vcan();
  ASSERT_TRUE(rx);
  can_frame err{};
  err.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  err.can_dlc = CAN_ERR_DLC;
  const ssize_t n = ::write(fd.get(), &err, sizeof err);
  if (n == static_cast<ssize_t>(sizeof err)) {
    EXPECT_FALSE(rx->receive(50).has_value());
  }
  SUCCEED() << "error frame write " << (n < 0 ? std::strerror(errno) : "accepted");
}

// Tests that a send on an interface taken down fails without blocking and is counted.
TEST(SocketCanVm, SendOnDownInterfaceFailsAndCounts) {
  REQUIRE_VCAN();
  auto tx = open_vcan();
  ASSERT_TRUE(tx);
  ASSERT_EQ(std::system("ip link set vcan0 down"), 0);
  CanFrame f;
  f.id = 0x1000155;
  f.length = 1;
  const Status s = tx->send(f);
  ASSERT_EQ(std::system("ip link set vcan0 up"), 0);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(tx->stats().send_failures, 1u);
  EXPECT_NE(s.message().find("vcan0"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace flotilla::hal::dronecan
