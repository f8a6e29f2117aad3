// Report lines a Lutra e-board sends, for the suites that play the board (FakeEboard).
#pragma once

namespace flotilla::hal::platypus::testing {

/// The GPS sensor's report of one valid RMC fix at 48 deg 07.038' N, 11 deg 31.000' E (kFixLat, kFixLon).
inline constexpr const char* kGpsFixReport =
    "{\"s1\":{\"type\":\"gps\",\"data\":\"$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*"
    "6A\"}}\n";
/// Where kGpsFixReport puts the boat, in degrees.
inline constexpr double kFixLat = 48.1173;
inline constexpr double kFixLon = 11.0 + 31.0 / 60.0;

}  // namespace flotilla::hal::platypus::testing
