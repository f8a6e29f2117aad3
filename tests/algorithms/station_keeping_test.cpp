#include "algorithms/station_keeping.h"

#include <gtest/gtest.h>

#include <random>

namespace flotilla::algorithms {
namespace {

constexpr double kTickS = 0.1;
constexpr double kGpsSigmaM = 0.3;  // the SIL's white GPS noise per axis

// A GPS fix of a vehicle truly at @p at.
Eigen::Vector2d fix(std::mt19937_64& rng, const Eigen::Vector2d& at) {
  std::normal_distribution<double> noise(0.0, kGpsSigmaM);
  return at + Eigen::Vector2d(noise(rng), noise(rng));
}

// Tests the point of the class: a boat truly on its point, whose fixes scatter by the SIL's GPS noise, is
// never sent back, although single fixes leave the 1 m tolerance many times (each would have been a turn).
TEST(StationKeeping, NoiseAloneNeverSendsTheBoatBack) {
  std::mt19937_64 rng(7);
  StationKeeping keeper(/*drift_m=*/2.0, /*tolerance_m=*/1.0);
  const Eigen::Vector2d point(5.0, -3.0);
  int returns = 0, fixes_outside_tolerance = 0;
  for (int k = 0; k < 3000; ++k) {  // 5 minutes at 10 Hz
    const Eigen::Vector2d f = fix(rng, point);
    if ((f - point).norm() > 1.0) ++fixes_outside_tolerance;
    if (keeper.should_return(k * kTickS, f, point)) ++returns;
  }
  EXPECT_EQ(returns, 0);
  EXPECT_GT(fixes_outside_tolerance, 0);
}

// Tests a real drift: pushed 3 m off, the boat is sent back within a few seconds (the average catches up),
// and keeps being sent back until the average is within the tolerance, not just inside the drift radius.
TEST(StationKeeping, DriftSendsTheBoatBackUntilWithinTolerance) {
  std::mt19937_64 rng(11);
  StationKeeping keeper(2.0, 1.0);
  const Eigen::Vector2d point(0.0, 0.0);
  double t = 0.0;
  for (int k = 0; k < 100; ++k, t += kTickS) EXPECT_FALSE(keeper.should_return(t, fix(rng, point), point));
  int ticks_to_return = 0;
  while (!keeper.should_return(t, fix(rng, {3.0, 0.0}), point) && ticks_to_return < 200) {
    ++ticks_to_return;
    t += kTickS;
  }
  EXPECT_GT(ticks_to_return, 0);    // not on the first fix out there: it is averaged
  EXPECT_LT(ticks_to_return, 100);  // but within 10 s
  for (int k = 0; k < 100; ++k, t += kTickS)
    EXPECT_TRUE(keeper.should_return(t, fix(rng, {1.5, 0.0}), point));  // inside 2 m, outside 1 m
  bool stopped = false;
  for (int k = 0; k < 200 && !stopped; ++k, t += kTickS)
    stopped = !keeper.should_return(t, fix(rng, point), point);
  EXPECT_TRUE(stopped);
}

// Tests that reset() forgets a return under way and the average (a new hold starts from the next fix).
TEST(StationKeeping, ResetForgetsTheReturnAndTheAverage) {
  StationKeeping keeper(2.0, 1.0);
  const Eigen::Vector2d point(0.0, 0.0);
  EXPECT_TRUE(keeper.should_return(0.0, {5.0, 0.0}, point));  // the first fix is the average
  keeper.reset();
  EXPECT_FALSE(keeper.should_return(0.1, {0.5, 0.0}, point));
}

// Tests drift_m <= tolerance_m: the tolerance rules, on the averaged fix.
TEST(StationKeeping, DriftBelowToleranceUsesTheTolerance) {
  StationKeeping keeper(0.0, 1.0);
  const Eigen::Vector2d point(0.0, 0.0);
  EXPECT_FALSE(keeper.should_return(0.0, {0.9, 0.0}, point));
  keeper.reset();
  EXPECT_TRUE(keeper.should_return(0.0, {1.1, 0.0}, point));
}

}  // namespace
}  // namespace flotilla::algorithms
