#include "hal/platypus/lutra_codec.h"

#include <gtest/gtest.h>

#include <string>

#include <limits>

namespace flotilla::hal::platypus {
namespace {

// Tests the thrust + rudder command line.
TEST(LutraCodec, EncodesThrustRudder) {
  EXPECT_EQ(encode_thrust_rudder(0.4, -0.25), "{\"m0\":{\"v\":0.400},\"s0\":{\"p\":-0.250}}\n");
}

// Tests the differential command line.
TEST(LutraCodec, EncodesDifferential) {
  EXPECT_EQ(encode_differential(0.4, 0.4), "{\"m0\":{\"v\":0.400},\"m1\":{\"v\":0.400}}\n");
}

// Tests that out-of-range values clamp to -1..1, NaN becomes 0, and the line stays under 200 bytes.
TEST(LutraCodec, ClampsAndStaysShort) {
  const std::string line = encode_differential(7.0, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(line, "{\"m0\":{\"v\":1.000},\"m1\":{\"v\":0.000}}\n");
  EXPECT_LT(encode_thrust_rudder(-1e308, 1e308).size(), kMaxCommandLineBytes);
}

// Tests the arm command.
TEST(LutraCodec, EncodesArm) {
  EXPECT_EQ(encode_arm(), "{\"e\":{\"cmd\":\"arm\"}}\n");
}

// Tests that the channel of "sN" must be plain digits (fuzz_lutra found {"s-2":...} decoded as channel -2).
TEST(LutraCodec, RejectsSignedChannel) {
  for (const char* key : {"s-2", "s+2", "s 2", "s99999999999"}) {
    const std::string line = std::string("{\"") + key + "\":{\"type\":\"battery\",\"data\":\"12.3\"}}";
    const auto r = decode_report(line);
    ASSERT_FALSE(r.ok()) << line;
    EXPECT_EQ(r.error(), std::string("report key '") + key + "' channel is not a number");
  }
  EXPECT_EQ(decode_report("{\"s07\":{\"type\":\"imu\",\"data\":\"1\"}}").value().channel, 7);
}

// Tests that a GPS report yields channel, type and the NMEA text.
TEST(LutraCodec, DecodesGpsReport) {
  auto r = decode_report("{\"s1\":{\"type\":\"gps\",\"data\":\"$GPRMC,1*00\"}}\r\n");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().channel, 1);
  EXPECT_EQ(r.value().type, "gps");
  EXPECT_EQ(r.value().data, "$GPRMC,1*00");
}

// Tests that debug text from the board is rejected as non-JSON.
TEST(LutraCodec, RejectsNonJson) {
  auto r = decode_report("Platypus firmware v4.2 starting");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind("not JSON", 0), 0u);
}

// Tests that a line cut in the middle of an object is rejected.
TEST(LutraCodec, RejectsPartialJson) {
  EXPECT_FALSE(decode_report("{\"s2\":{\"type\":\"batt").ok());
}

// Tests that JSON of the wrong shape names what is missing.
TEST(LutraCodec, RejectsWrongShape) {
  EXPECT_EQ(decode_report("{\"s2\":{\"data\":\"1\"}}").error(), "report s2 has no string \"type\"");
  EXPECT_EQ(decode_report("{\"x\":{}}").error(), "report key 'x' is not sN");
  EXPECT_EQ(decode_report("{\"sA\":{}}").error(), "report key 'sA' channel is not a number");
  EXPECT_EQ(decode_report("[1,2]").error(), "report is not a one-key JSON object");
}

// Tests that numeric data is kept as its JSON text.
TEST(LutraCodec, KeepsNumericDataAsText) {
  auto r = decode_report("{\"s3\":{\"type\":\"imu\",\"data\":12.5}}");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().data, "12.5");
}

}  // namespace
}  // namespace flotilla::hal::platypus
