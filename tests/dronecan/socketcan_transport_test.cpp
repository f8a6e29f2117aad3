#include "hal/dronecan/socketcan_transport.h"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <net/if.h>
#include <sys/socket.h>

#include "kb/unique_fd.h"
#include "tests/dronecan/vcan.h"

namespace flotilla::hal::dronecan {
namespace {

using testing::kInterface;

// Tests that opening a missing interface fails with a message naming it (or naming missing SocketCAN).
TEST(SocketCanTransport, OpenMissingInterfaceFailsWithMessage) {
  auto t = SocketCanTransport::open("nosuchcan9");
  ASSERT_FALSE(t.ok());
  EXPECT_TRUE(t.error().find("nosuchcan9") != std::string::npos ||
              t.error().find("PF_CAN") != std::string::npos)
      << t.error();
}

// Tests that an over-long interface name is rejected before any syscall.
TEST(SocketCanTransport, RejectsLongInterfaceName) {
  auto t = SocketCanTransport::open("a_very_long_can_name0");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().find("dronecan.iface"), std::string::npos);
}

// Tests that a frame written on one socket is read on another bound to the same vcan.
TEST(SocketCanTransport, RoundTripsExtendedFrameOnVcan) {
  REQUIRE_VCAN();
  auto tx = SocketCanTransport::open(kInterface);
  auto rx = SocketCanTransport::open(kInterface);
  ASSERT_TRUE(tx.ok()) << tx.error();
  ASSERT_TRUE(rx.ok()) << rx.error();
  CanFrame f;
  f.id = 0x1004060A;
  f.length = 3;
  f.data = {1, 2, 0xC0};
  ASSERT_TRUE((tx.value())->send(f).ok());
  auto got = (rx.value())->receive(1000);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, f);
}

// Tests that a kernel filter keeps out frames of other ids.
TEST(SocketCanTransport, FilterDropsOtherIds) {
  REQUIRE_VCAN();
  auto tx = SocketCanTransport::open(kInterface);
  auto rx = SocketCanTransport::open(kInterface, {CanFilter{341u << 8, 0xFFFFu << 8}});
  ASSERT_TRUE(tx.ok()) << tx.error();
  ASSERT_TRUE(rx.ok()) << rx.error();
  CanFrame other;
  other.id = (16u << 24) | (1030u << 8) | 5u;
  other.length = 1;
  CanFrame wanted = other;
  wanted.id = (16u << 24) | (341u << 8) | 5u;
  ASSERT_TRUE((tx.value())->send(other).ok());
  ASSERT_TRUE((tx.value())->send(wanted).ok());
  auto got = (rx.value())->receive(1000);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->id, wanted.id);
}

// Tests that receive returns nullopt after its timeout when nothing arrives.
TEST(SocketCanTransport, ReceiveTimesOut) {
  REQUIRE_VCAN();
  auto rx = SocketCanTransport::open(kInterface);
  ASSERT_TRUE(rx.ok()) << rx.error();
  EXPECT_FALSE((rx.value())->receive(20).has_value());
}

}  // namespace
}  // namespace flotilla::hal::dronecan
