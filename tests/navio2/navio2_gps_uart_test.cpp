// Navio2Platform with its GPS on a UART (navio2.gps=uart): NAV-PVT frames written to a real pseudo-terminal
// (tests/navio2/fake_gps_uart.h) give the boat its fix; a receiver that hangs up is a lost device.
#include <gtest/gtest.h>

#include <memory>

#include "hal/navio2/navio2_platform.h"
#include "hal/navio2/ublox_serial.h"
#include "hal/platypus/serial_port.h"
#include "tests/navio2/fake_gps_uart.h"
#include "tests/navio2/nav_pvt_sample.h"
#include "tests/navio2/navio2_board_test.h"

namespace flotilla::hal::navio2 {
namespace {

class Navio2GpsUartTest : public testing::Navio2BoardTest {
 protected:
  void SetUp() override {
    ASSERT_TRUE(uart.ok());
    // The daemon's builder for navio2.gps=uart (daemon/platform_factory.cpp), on the pty.
    auto port = platypus::SerialPort::open(uart.tty(), 115200);
    ASSERT_TRUE(port.ok()) << port.error();
    auto p = Navio2Platform::create(config, frame(), std::make_unique<UbloxSerial>(std::move(port).value()));
    ASSERT_TRUE(p.ok()) << p.error();
    boat = std::move(p).value();
  }
  // Sends a fix moving east at `ve` m/s, then senses until the boat has it (a pty delivers asynchronously).
  bool fix(double ve, double& now_s) {
    if (!uart.send(testing::nav_pvt_frame_at(kLat, kLon, 0.0, ve))) return false;
    for (int i = 0; i < 100; ++i) {
      uart.delivered(10);
      boat->sense(now_s);
      now_s += 0.01;
      if (boat->status() == kStatusOk) return true;
    }
    return false;
  }

  testing::FakeGpsUart uart;
  std::unique_ptr<Navio2Platform> boat;
};

// Tests that create asks the receiver on the UART for NAV-PVT (CFG-MSG written to the port).
TEST_F(Navio2GpsUartTest, CreateEnablesNavPvtOnTheUart) {
  EXPECT_EQ(uart.receive(1000), encode_cfg_msg_rate(kUbxClassNav, kUbxIdNavPvt, 1));
}

// Tests that NAV-PVT frames on the UART give the platform its fix: position, speed, heading, status OK, and
// the boat drives.
TEST_F(Navio2GpsUartTest, NavPvtOnTheUartGivesAFix) {
  double now = 0.1;
  boat->sense(now);
  EXPECT_TRUE(boat->status() & kStatusReducedSensing) << "no fix yet";
  ASSERT_TRUE(fix(1.0, now));
  EXPECT_LT(boat->pose().position.norm(), 0.01);
  EXPECT_NEAR(boat->pose().speed_mps, 1.0, 1e-6);
  EXPECT_NEAR(boat->pose().heading_rad, 0.0, 1e-6);  // east
  EXPECT_EQ(boat->gps().port_failures(), 0u);
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  EXPECT_GT(boat->thrust_pulse_us(), 1200.0);
}

// Tests that a receiver that hangs up makes the platform lost, naming the tty, so it is rebuilt.
TEST_F(Navio2GpsUartTest, HungUpUartIsLost) {
  double now = 0.1;
  ASSERT_TRUE(fix(1.0, now));
  uart.unplug();
  boat->sense(now + 0.1);
  EXPECT_EQ(boat->status(), kStatusFailed);
  EXPECT_NE(boat->lost_reason().find(uart.tty()), std::string::npos) << boat->lost_reason();
}

}  // namespace
}  // namespace flotilla::hal::navio2
