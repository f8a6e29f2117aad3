#include "hal/navio2/ubx.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "tests/navio2/nav_pvt_sample.h"

namespace flotilla::hal::navio2 {
namespace {

// Tests the Fletcher checksum against the well-known NAV-PVT poll frame B5 62 01 07 00 00 08 19.
TEST(Ubx, EncodesPollWithKnownChecksum) {
  auto frame = encode_ubx(kUbxClassNav, kUbxIdNavPvt, {});
  ASSERT_TRUE(frame.ok()) << frame.error();
  EXPECT_EQ(frame.value(), (std::vector<uint8_t>{0xB5, 0x62, 0x01, 0x07, 0x00, 0x00, 0x08, 0x19}));
}

// Tests the CFG-MSG frame that turns NAV-PVT on at every solution.
TEST(Ubx, EncodesCfgMsgRate) {
  EXPECT_EQ(encode_cfg_msg_rate(kUbxClassNav, kUbxIdNavPvt, 1),
            (std::vector<uint8_t>{0xB5, 0x62, 0x06, 0x01, 0x03, 0x00, 0x01, 0x07, 0x01, 0x13, 0x51}));
}

// Tests that a frame fed one byte at a time is found once, with its payload.
TEST(UbxParser, ParsesByteByByte) {
  UbxParser parser;
  for (uint8_t b : testing::nav_pvt_frame()) parser.feed({&b, 1});
  auto frame = parser.next_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->payload.size(), kNavPvtPayloadBytes);
  EXPECT_FALSE(parser.next_frame().has_value());
}

// Tests that garbage (NMEA text, idle 0xFF, a lone sync byte) before a frame is skipped and counted.
TEST(UbxParser, SkipsGarbage) {
  UbxParser parser;
  std::vector<uint8_t> stream = {'$', 'G', 'P', 0xFF, 0xFF, 0xB5, 0x00};
  const auto frame = testing::nav_pvt_frame();
  stream.insert(stream.end(), frame.begin(), frame.end());
  parser.feed(stream);
  EXPECT_TRUE(parser.next_frame().has_value());
  EXPECT_EQ(parser.stats().skipped_bytes, 7u);
}

// Tests that a frame with a bad checksum is rejected and the good frame after it is still found.
TEST(UbxParser, ResyncsAfterBadChecksum) {
  UbxParser parser;
  auto bad = testing::nav_pvt_frame();
  bad[30] ^= 0x40;
  const auto good = testing::nav_pvt_frame();
  bad.insert(bad.end(), good.begin(), good.end());
  parser.feed(bad);
  EXPECT_TRUE(parser.next_frame().has_value());
  EXPECT_FALSE(parser.next_frame().has_value());
  EXPECT_EQ(parser.stats().checksum_errors, 1u);
  EXPECT_EQ(parser.stats().frames, 1u);
}

// Tests that a false sync with an absurd length does not swallow the real frame behind it.
TEST(UbxParser, ResyncsAfterFalseSyncWithHugeLength) {
  UbxParser parser(512);
  std::vector<uint8_t> stream = {0xB5, 0x62, 0x01, 0x07, 0xFF, 0xFF};
  const auto frame = testing::nav_pvt_frame();
  stream.insert(stream.end(), frame.begin(), frame.end());
  parser.feed(stream);
  EXPECT_TRUE(parser.next_frame().has_value());
  EXPECT_EQ(parser.stats().oversize, 1u);
}

// Tests that NAV-PVT fields come out in SI units from their documented offsets.
TEST(NavPvt, DecodesFields) {
  UbxFrame frame{kUbxClassNav, kUbxIdNavPvt, testing::nav_pvt_payload()};
  auto pvt = decode_nav_pvt(frame);
  ASSERT_TRUE(pvt.ok()) << pvt.error();
  const NavPvt& n = pvt.value();
  EXPECT_EQ(n.itow_ms, 345600123u);
  EXPECT_EQ(n.year, 2025);
  EXPECT_EQ(n.second, 56);
  EXPECT_EQ(n.fix_type, UbxFixType::k3d);
  EXPECT_TRUE(n.usable());
  EXPECT_EQ(n.satellites, 11);
  EXPECT_NEAR(n.latitude_deg, 47.6123456, 1e-9);
  EXPECT_NEAR(n.longitude_deg, -122.3456789, 1e-9);
  EXPECT_NEAR(n.height_ellipsoid_m, -12.345, 1e-9);
  EXPECT_NEAR(n.horizontal_accuracy_m, 1.5, 1e-9);
  EXPECT_NEAR(n.velocity_north_mps, 1.234, 1e-9);
  EXPECT_NEAR(n.velocity_east_mps, -0.567, 1e-9);
  EXPECT_NEAR(n.heading_of_motion_deg, 335.12345, 1e-9);
  EXPECT_NEAR(n.pdop, 1.38, 1e-9);
}

// Tests that a fix without gnssFixOK is not usable.
TEST(NavPvt, NotUsableWithoutFixOk) {
  auto payload = testing::nav_pvt_payload();
  payload[21] = 0;
  auto pvt = decode_nav_pvt(UbxFrame{kUbxClassNav, kUbxIdNavPvt, payload});
  ASSERT_TRUE(pvt.ok());
  EXPECT_FALSE(pvt.value().usable());
}

// Tests that a payload of the wrong length is rejected by length.
TEST(NavPvt, RejectsWrongLength) {
  auto pvt = decode_nav_pvt(UbxFrame{kUbxClassNav, kUbxIdNavPvt, std::vector<uint8_t>(84, 0)});
  ASSERT_FALSE(pvt.ok());
  EXPECT_EQ(pvt.error(), "NAV-PVT length 84 is not 92");
}

// Tests that a checksummed NAV-PVT whose int32 position fields lie off the globe is refused, not reported as
// a usable 3D fix (fuzz_ubx found latitude 214.7 degrees accepted; the edges +-90 / +-180 stay valid).
TEST(NavPvt, RejectsPositionOffTheGlobe) {
  for (const auto& [lat, lon] : {std::pair{90.0000001, 0.0}, std::pair{-214.7, 10.0}, std::pair{0.0, 180.5},
                                 std::pair{0.0, -214.7483648}}) {
    auto payload = testing::nav_pvt_payload();
    testing::put32(payload, 24, static_cast<int64_t>(std::llround(lon * 1e7)));
    testing::put32(payload, 28, static_cast<int64_t>(std::llround(lat * 1e7)));
    auto pvt = decode_nav_pvt(UbxFrame{kUbxClassNav, kUbxIdNavPvt, payload});
    ASSERT_FALSE(pvt.ok()) << lat << "," << lon;
    EXPECT_NE(pvt.error().find("outside [-90, 90] x [-180, 180]"), std::string::npos) << pvt.error();
  }
  auto edge = testing::nav_pvt_payload();
  testing::put32(edge, 24, -1800000000);
  testing::put32(edge, 28, 900000000);
  auto pvt = decode_nav_pvt(UbxFrame{kUbxClassNav, kUbxIdNavPvt, edge});
  ASSERT_TRUE(pvt.ok());
  EXPECT_TRUE(pvt.value().usable());
}

}  // namespace
}  // namespace flotilla::hal::navio2
