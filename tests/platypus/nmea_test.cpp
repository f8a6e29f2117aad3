#include "hal/platypus/nmea.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>

namespace flotilla::hal::platypus {
namespace {

constexpr const char* kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A";
constexpr const char* kGga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47";

// `body` ("$...", no '*') with its correct checksum appended.
std::string with_checksum(const std::string& body) {
  unsigned x = 0;
  for (size_t i = 1; i < body.size(); ++i) x ^= static_cast<unsigned char>(body[i]);
  char tail[4];
  std::snprintf(tail, sizeof tail, "*%02X", x);
  return body + tail;
}

// Tests that the textbook RMC and GGA sentences pass the checksum, with or without CR/LF.
TEST(Nmea, AcceptsValidChecksums) {
  EXPECT_TRUE(verify_nmea_checksum(kRmc).ok());
  EXPECT_TRUE(verify_nmea_checksum(std::string(kGga) + "\r\n").ok());
}

// Tests that a corrupted character is caught and the message gives both checksums.
TEST(Nmea, RejectsBadChecksum) {
  std::string bad = kRmc;
  bad[20] = '9';
  const Status s = verify_nmea_checksum(bad);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind("NMEA checksum 6A, computed ", 0), 0u) << s.message();
}

// Tests that a sentence without '*hh' is rejected.
TEST(Nmea, RequiresChecksum) {
  EXPECT_EQ(verify_nmea_checksum("$GPRMC,123519,A").message(),
            "NMEA checksum missing (need '*hh' at the end)");
}

// Tests ddmm.mmmm to degrees, with south and west negative.
TEST(Nmea, ConvertsCoordinates) {
  EXPECT_NEAR(parse_nmea_coordinate("4807.038", "N").value(), 48.1173, 1e-9);
  EXPECT_NEAR(parse_nmea_coordinate("01131.000", "W").value(), -11.516666667, 1e-8);
  EXPECT_NEAR(parse_nmea_coordinate("3345.1234", "S").value(), -(33 + 45.1234 / 60), 1e-12);
}

// Tests that minutes of 60 or more and bad hemispheres are rejected by name.
TEST(Nmea, RejectsBadCoordinates) {
  EXPECT_EQ(parse_nmea_coordinate("4860.000", "N").error(), "coordinate '4860.000' minutes >= 60");
  EXPECT_EQ(parse_nmea_coordinate("4807.038", "X").error(), "hemisphere 'X' is not N, S, E or W");
  EXPECT_FALSE(parse_nmea_coordinate("487.038", "N").ok());
}

// Tests that RMC yields position, speed in m/s and course.
TEST(Nmea, ParsesRmc) {
  auto rmc = parse_rmc(kRmc);
  ASSERT_TRUE(rmc.ok()) << rmc.error();
  EXPECT_TRUE(rmc.value().valid);
  EXPECT_NEAR(rmc.value().latitude_deg, 48.1173, 1e-9);
  EXPECT_NEAR(rmc.value().longitude_deg, 11.516666667, 1e-8);
  EXPECT_NEAR(rmc.value().speed_mps, 22.4 * 1852.0 / 3600.0, 1e-9);
  EXPECT_DOUBLE_EQ(*rmc.value().course_deg, 84.4);
}

// Tests that a GN talker with an empty course parses and leaves the course unset.
TEST(Nmea, ParsesMultiConstellationRmcWithoutCourse) {
  auto rmc = parse_rmc("$GNRMC,010203.00,A,3345.1234,S,07030.5000,W,0.50,,010125,,,A*57");
  ASSERT_TRUE(rmc.ok()) << rmc.error();
  EXPECT_LT(rmc.value().longitude_deg, -70.0);
  EXPECT_FALSE(rmc.value().course_deg.has_value());
}

// Tests that a void RMC (status V, empty fields) parses as not valid.
TEST(Nmea, ParsesVoidRmc) {
  auto rmc = parse_rmc("$GPRMC,010203.00,V,,,,,,,010125,,,N*7A");
  ASSERT_TRUE(rmc.ok()) << rmc.error();
  EXPECT_FALSE(rmc.value().valid);
}

// Tests that GGA yields fix quality, satellites, HDOP and altitude.
TEST(Nmea, ParsesGga) {
  auto gga = parse_gga(kGga);
  ASSERT_TRUE(gga.ok()) << gga.error();
  EXPECT_EQ(gga.value().fix_quality, 1);
  EXPECT_EQ(gga.value().satellites, 8);
  EXPECT_DOUBLE_EQ(gga.value().hdop, 0.9);
  EXPECT_DOUBLE_EQ(gga.value().altitude_msl_m, 545.4);
}

// Tests that a GGA without a fix parses with quality 0.
TEST(Nmea, ParsesNoFixGga) {
  auto gga = parse_gga("$GPGGA,010203.00,,,,,0,00,99.99,,,,,,*66");
  ASSERT_TRUE(gga.ok()) << gga.error();
  EXPECT_EQ(gga.value().fix_quality, 0);
}

// Tests that parse_rmc refuses a GGA sentence.
TEST(Nmea, RmcRejectsOtherTypes) {
  EXPECT_EQ(parse_rmc(kGga).error(), "not an RMC sentence");
}

// Tests that checksummed sentences with non-finite or negative numbers are refused, naming the field
// (fuzz_nmea's invariants: from_chars reads "nan" and "inf", and a NaN speed passed the "< 0" check).
TEST(Nmea, RejectsNonFiniteAndNegativeFields) {
  const std::pair<std::string, std::string> cases[] = {
      {"$GPRMC,123519,A,4807.038,N,01131.000,E,nan,084.4,230394,003.1,W", "RMC speed 'nan'"},
      {"$GPRMC,123519,A,4807.038,N,01131.000,E,inf,084.4,230394,003.1,W", "RMC speed 'inf'"},
      {"$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,nan,230394,003.1,W", "RMC course 'nan'"},
      {"$GPGGA,123519,4807.038,N,01131.000,E,1,-8,0.9,545.4,M,46.9,M,,", "GGA satellites '-8'"},
      {"$GPGGA,123519,4807.038,N,01131.000,E,1,08,nan,545.4,M,46.9,M,,", "GGA hdop 'nan'"},
      {"$GPGGA,123519,4807.038,N,01131.000,E,1,08,-0.9,545.4,M,46.9,M,,", "GGA hdop '-0.9'"},
      {"$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,inf,M,46.9,M,,", "GGA altitude 'inf'"},
  };
  for (const auto& [body, field] : cases) {
    const std::string sentence = with_checksum(body);
    std::string error = "accepted";
    if (body[3] == 'R') {
      if (auto r = parse_rmc(sentence); !r.ok()) error = r.error();
    } else if (auto g = parse_gga(sentence); !g.ok()) {
      error = g.error();
    }
    EXPECT_EQ(error, field + " malformed") << sentence;
  }
}

// Tests that a latitude must carry N or S and a longitude E or W (fuzz_nmea, CI: "$GeRMC,,A,14000,W,07000,W"
// was a valid fix at latitude -140 degrees).
TEST(Nmea, RefusesAHemisphereOnTheWrongAxis) {
  EXPECT_EQ(parse_rmc(with_checksum("$GPRMC,,A,14000,W,07000,W,00,,")).error(),
            "RMC latitude: hemisphere 'W' is not N or S");
  EXPECT_EQ(parse_rmc(with_checksum("$GPRMC,,A,4807.038,N,4807.038,N,00,,")).error(),
            "RMC longitude: hemisphere 'N' is not E or W");
  EXPECT_EQ(parse_gga(with_checksum("$GPGGA,1,01131.000,E,01131.000,E,1,08,0.9,5,M,4,M,,")).error(),
            "GGA latitude: hemisphere 'E' is not N or S");
}

}  // namespace
}  // namespace flotilla::hal::platypus
