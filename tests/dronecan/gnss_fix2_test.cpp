#include "hal/dronecan/gnss_fix2.h"

#include <gtest/gtest.h>

namespace flotilla::hal::dronecan {
namespace {

GnssFix2 sample() {
  GnssFix2 m;
  m.timestamp_us = 123456789012ull;
  m.gnss_timestamp_us = (1ull << 55) + 5;
  m.gnss_time_standard = 2;
  m.num_leap_seconds = 18;
  m.longitude_deg_1e8 = -12234567890LL;  // -122.3456789 deg
  m.latitude_deg_1e8 = 4761234567LL;     // 47.61234567 deg
  m.height_ellipsoid_mm = -25000;
  m.height_msl_mm = 12000;
  m.ned_velocity_mps = {1.5f, -0.25f, 0.125f};
  m.sats_used = 14;
  m.status = GnssFix2::k3dFix;
  m.mode = 2;
  m.sub_mode = 1;
  m.pdop = 1.5f;
  return m;
}

// Tests that a fix without covariance or ECEF is 400 bits (50 bytes) and round trips.
TEST(GnssFix2Codec, RoundTripsMinimalFix) {
  const GnssFix2 m = sample();
  auto bytes = encode(m);
  ASSERT_TRUE(bytes.ok()) << bytes.error();
  EXPECT_EQ(bytes.value().size(), 50u);
  auto decoded = decode_gnss_fix2(bytes.value());
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(decoded.value(), m);
  EXPECT_NEAR(decoded.value().latitude_deg(), 47.61234567, 1e-12);
}

// Tests that covariance (length-prefixed) and the tail-optimised ECEF element, with its own length-prefixed
// covariance, round trip: 400 bits + 6 covariance halves + the 216-bit element + 3 element halves = 95 bytes.
TEST(GnssFix2Codec, RoundTripsCovarianceAndEcef) {
  GnssFix2 m = sample();
  m.covariance = {0.5f, 0.25f, 4.0f, 1.0f, 2.0f, 8.0f};
  m.ecef = EcefPositionVelocity{
      {0.5f, -1.0f, 2.0f}, {-2'694'892'123LL, -4'297'418'456LL, 3'854'579'789LL}, {0.25f, 0.5f, 1.0f}};
  auto bytes = encode(m);
  ASSERT_TRUE(bytes.ok()) << bytes.error();
  EXPECT_EQ(bytes.value().size(), (400u + 6 * 16 + 216 + 3 * 16) / 8);
  auto decoded = decode_gnss_fix2(bytes.value());
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(decoded.value(), m);
}

// Tests the DSDL order of ECEFPositionVelocity: float32[3] velocity_xyz first (byte-aligned at byte 50 of a
// fix without covariance), then int36[3] position_xyz_mm, void6 and the 6-bit covariance length.
TEST(GnssFix2Codec, EcefElementStartsWithVelocity) {
  GnssFix2 m = sample();
  m.ecef = EcefPositionVelocity{{1.0f, 0.0f, 0.0f}, {1, 0, 0}, {}};
  auto bytes = encode(m);
  ASSERT_TRUE(bytes.ok()) << bytes.error();
  ASSERT_EQ(bytes.value().size(), 50u + 27u);
  const std::vector<uint8_t> velocity_x(bytes.value().begin() + 50, bytes.value().begin() + 54);
  EXPECT_EQ(velocity_x, (std::vector<uint8_t>{0x00, 0x00, 0x80, 0x3F}));  // 1.0f little-endian
  EXPECT_EQ(bytes.value()[62], 0x01);  // position_xyz_mm[0] = 1: its low byte right after the velocity
}

// Tests that an ECEF element cut short is rejected rather than read as garbage.
TEST(GnssFix2Codec, RejectsTruncatedEcefElement) {
  GnssFix2 m = sample();
  m.ecef = EcefPositionVelocity{{1.0f, 2.0f, 3.0f}, {4, 5, 6}, {}};
  auto bytes = encode(m).value();
  bytes.resize(50 + 20);
  auto decoded = decode_gnss_fix2(bytes);
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.error(), "Fix2 ECEF element truncated (160 bits, needs 216)");
}

// Tests that a sats_used above 6 bits is rejected by name.
TEST(GnssFix2Codec, RejectsWideSatsUsed) {
  GnssFix2 m = sample();
  m.sats_used = 70;
  auto bytes = encode(m);
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.error(), "sats_used 70 exceeds uint6");
}

// Tests that a truncated payload names the field where it ran out.
TEST(GnssFix2Codec, NamesTruncatedField) {
  auto bytes = encode(sample()).value();
  bytes.resize(20);
  auto decoded = decode_gnss_fix2(bytes);
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.error(), "Fix2 truncated at longitude_deg_1e8 (length 20)");
}

}  // namespace
}  // namespace flotilla::hal::dronecan
