// NMEA 0183 sentences the Lutra e-board forwards from its GPS: RMC (position, speed, course) and GGA
// (fix quality, satellites, altitude). Any talker id is accepted ($GP, $GN, $GL, ...); the checksum is
// required.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "hal/result.h"
#include "kb/status.h"

namespace flotilla::hal::platypus {

/// Metres per second in one knot.
inline constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

/// A parsed $--RMC sentence.
struct RmcSentence {
  std::string utc_time;              ///< hhmmss(.sss) as sent
  bool valid = false;                ///< status field 'A' (a 'V' sentence carries no usable position)
  double latitude_deg = 0.0;         ///< north positive (0 when !valid and the field is empty)
  double longitude_deg = 0.0;        ///< east positive
  double speed_mps = 0.0;            ///< speed over ground
  std::optional<double> course_deg;  ///< course over ground, clockwise from true north, if sent
};

/// A parsed $--GGA sentence.
struct GgaSentence {
  std::string utc_time;
  int fix_quality = 0;  ///< 0 invalid, 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float, ...
  int satellites = 0;
  double hdop = 0.0;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_msl_m = 0.0;
};

/// Checks "$...*hh": the XOR of the characters between '$' and '*' must equal hh (hex, either case).
/// Trailing CR/LF is ignored. Fails naming what is wrong ("NMEA checksum 6B, computed 6A").
Status verify_nmea_checksum(std::string_view sentence);

/// Converts an NMEA coordinate ("4807.038" with "N", "01131.000" with "E") to signed degrees.
/// Fails if the digits are malformed, minutes >= 60, the hemisphere is not N/S/E/W, or the result exceeds
/// 90/180.
Result<double> parse_nmea_coordinate(std::string_view value, std::string_view hemisphere);

/// Parses a $--RMC sentence (checksum verified). Fails naming the field that is malformed (numbers must be
/// finite; speed >= 0; course 0..360).
Result<RmcSentence> parse_rmc(std::string_view sentence);

/// Parses a $--GGA sentence (checksum verified). Fails naming the field that is malformed (numbers must be
/// finite; satellites and hdop >= 0).
Result<GgaSentence> parse_gga(std::string_view sentence);

/// The three-letter sentence type ("RMC", "GGA", ...) of "$ttXXX,...", or empty if it is not a sentence.
std::string_view nmea_sentence_type(std::string_view sentence);

}  // namespace flotilla::hal::platypus
