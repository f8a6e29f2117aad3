// UbloxSerial on a real pseudo-terminal (tests/navio2/fake_gps_uart.h plays the receiver).
#include "hal/navio2/ublox_serial.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/navio2/fake_gps_uart.h"
#include "tests/navio2/nav_pvt_sample.h"

namespace flotilla::hal::navio2 {
namespace {

using testing::FakeGpsUart;

std::unique_ptr<UbloxSerial> open_receiver(const FakeGpsUart& uart) {
  auto port = platypus::SerialPort::open(uart.tty(), 115200);
  if (!port.ok()) {
    ADD_FAILURE() << port.error();
    return nullptr;
  }
  return std::make_unique<UbloxSerial>(std::move(port).value());
}

// Tests that enable_nav_pvt writes CFG-MSG for NAV-PVT to the receiver.
TEST(UbloxSerial, EnableNavPvtWritesCfgMsg) {
  FakeGpsUart uart;
  ASSERT_TRUE(uart.ok());
  auto gps = open_receiver(uart);
  ASSERT_TRUE(gps);
  ASSERT_TRUE(gps->enable_nav_pvt().ok());
  EXPECT_EQ(uart.receive(1000), encode_cfg_msg_rate(kUbxClassNav, kUbxIdNavPvt, 1));
}

// Tests that a NAV-PVT written among NMEA text is decoded, and that a poll with nothing waiting returns at
// once.
TEST(UbloxSerial, DecodesNavPvtAmongNmea) {
  FakeGpsUart uart;
  ASSERT_TRUE(uart.ok());
  auto gps = open_receiver(uart);
  ASSERT_TRUE(gps);
  EXPECT_FALSE(gps->poll());
  const std::string nmea = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n";
  std::vector<uint8_t> bytes(nmea.begin(), nmea.end());
  const auto frame = testing::nav_pvt_frame();
  bytes.insert(bytes.end(), frame.begin(), frame.end());
  ASSERT_TRUE(uart.send(bytes));
  ASSERT_TRUE(uart.delivered(1000));
  bool got = false;
  for (int i = 0; i < 100 && !got; ++i) {
    got = gps->poll();
    if (!got) uart.delivered(10);
  }
  ASSERT_TRUE(got);
  ASSERT_TRUE(gps->latest());
  EXPECT_NEAR(gps->latest()->latitude_deg, 47.6123456, 1e-9);
  EXPECT_EQ(gps->stats().nav_pvt, 1u);
  EXPECT_GE(gps->parser_stats().skipped_bytes, nmea.size());
  EXPECT_EQ(gps->port_failures(), 0u);
}

// Tests that a receiver that hangs up (the pty closed, as an unplugged USB receiver) is a port failure.
TEST(UbloxSerial, HangUpIsAPortFailure) {
  FakeGpsUart uart;
  ASSERT_TRUE(uart.ok());
  auto gps = open_receiver(uart);
  ASSERT_TRUE(gps);
  uart.unplug();
  EXPECT_FALSE(gps->poll());
  EXPECT_EQ(gps->port_failures(), 1u);
  EXPECT_NE(gps->last_error().find(uart.tty()), std::string::npos) << gps->last_error();
}

}  // namespace
}  // namespace flotilla::hal::navio2
