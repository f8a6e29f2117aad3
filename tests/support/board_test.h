// BoardTest: the base of a hardware-board suite's fixture. The board's fake GPS reports the boat at the
// test origin (kLat, kLon), and frame() is the fleet frame anchored there, as flotillad makes it from
// frame.origin. Header-only: the suites that use it link hal through their board library.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "hal/geodesy.h"

namespace flotilla::testing {

template <double LatDeg, double LonDeg>
class BoardTest : public ::testing::Test {
 protected:
  static constexpr double kLat = LatDeg;  ///< degrees north
  static constexpr double kLon = LonDeg;  ///< degrees east

  /// The ENU frame at (kLat, kLon, 0 m). The origin is a constant of the suite, so a refused one is a broken
  /// test: it prints the reason and aborts.
  static hal::EnuFrame frame() {
    auto frame = hal::EnuFrame::create(hal::GeoPoint{kLat, kLon, 0.0});
    if (!frame.ok()) {
      std::fprintf(stderr, "test origin refused: %s\n", frame.error().c_str());
      std::abort();
    }
    return frame.value();
  }
};

}  // namespace flotilla::testing
