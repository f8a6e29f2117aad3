#include "algorithms/mission_outcome.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace flotilla::algorithms {
namespace {

const Eigen::Vector2d kPhotographer(0.0, 0.0);
const Eigen::Vector2d kVip(10.0, 0.0);
const Eigen::Vector2d kBlocking(5.0, 0.0);  // on the line of sight
const Eigen::Vector2d kAside(5.0, 5.0);     // 5 m off it: clearance 4 m with the 1 m default radius

MissionOutcomeAccumulator make_accumulator(const MissionOutcomeParams& params = {}) {
  auto created = MissionOutcomeAccumulator::create(params);
  if (!created.ok()) ADD_FAILURE() << created.error();
  return std::move(created).value();
}

// Runs ticks k = 0..last_k at 10 Hz (t = k/10) with one protector, aside when exposed(k), blocking otherwise.
MissionOutcome run_timeline(int last_k, const std::function<bool(int)>& exposed,
                            const MissionOutcomeParams& params = {}) {
  MissionOutcomeAccumulator acc = make_accumulator(params);
  for (int k = 0; k <= last_k; ++k) {
    const std::vector<Eigen::Vector2d> protectors = {exposed(k) ? kAside : kBlocking};
    EXPECT_TRUE(acc.add_tick(k / 10.0, kPhotographer, kVip, protectors).ok());
  }
  return acc.outcome();
}

// Tests that a 1.5 s exposure (shorter than the 2 s threshold) is not a failure and is measured exactly.
TEST(MissionOutcome, ShortExposureDoesNotFail) {
  const MissionOutcome out = run_timeline(50, [](int k) { return k >= 10 && k < 25; });
  EXPECT_FALSE(out.failed);
  EXPECT_FALSE(out.first_failure_s.has_value());
  EXPECT_DOUBLE_EQ(out.total_time_s, 5.0);
  EXPECT_NEAR(out.exposed_time_s, 1.5, 1e-9);
  EXPECT_NEAR(out.longest_exposure_s, 1.5, 1e-12);
  EXPECT_NEAR(out.covered_fraction, 0.7, 1e-9);
  EXPECT_EQ(out.ticks, 51u);
}

// Tests that a 2.5 s exposure fails exactly 2 s after it started.
TEST(MissionOutcome, LongExposureFailsAtThreshold) {
  const MissionOutcome out = run_timeline(50, [](int k) { return k >= 10 && k < 35; });
  EXPECT_TRUE(out.failed);
  ASSERT_TRUE(out.first_exposure_failure_s.has_value());
  EXPECT_DOUBLE_EQ(*out.first_exposure_failure_s, 3.0);
  EXPECT_DOUBLE_EQ(*out.first_failure_s, 3.0);
  EXPECT_EQ(out.exposure_failures, 1u);
  EXPECT_NEAR(out.longest_exposure_s, 2.5, 1e-12);
  EXPECT_FALSE(out.first_collision_s.has_value());
}

// Tests that two separate 1.5 s exposures do not add up to a failure, though both count as exposed time.
TEST(MissionOutcome, BrokenExposuresDoNotAccumulate) {
  const MissionOutcome out =
      run_timeline(60, [](int k) { return (k >= 10 && k < 25) || (k >= 30 && k < 45); });
  EXPECT_FALSE(out.failed);
  EXPECT_NEAR(out.exposed_time_s, 3.0, 1e-9);
  EXPECT_NEAR(out.longest_exposure_s, 1.5, 1e-12);
  EXPECT_NEAR(out.covered_fraction, 0.5, 1e-9);
}

// Tests that an exposure of exactly exposure_s (ticks 1.0 .. 2.9, covered again at 3.0) fails at 3.0.
TEST(MissionOutcome, ExposureOfExactlyThresholdFails) {
  const MissionOutcome out = run_timeline(40, [](int k) { return k >= 10 && k < 30; });
  EXPECT_TRUE(out.failed);
  EXPECT_DOUBLE_EQ(*out.first_failure_s, 3.0);
}

// Tests that exposure_s = 0 fails at the first exposed tick.
TEST(MissionOutcome, ZeroExposureFailsImmediately) {
  MissionOutcomeParams params;
  params.exposure_s = 0.0;
  const MissionOutcome out = run_timeline(
      20, [](int k) { return k == 7; }, params);
  EXPECT_TRUE(out.failed);
  EXPECT_DOUBLE_EQ(*out.first_failure_s, 0.7);
}

// Tests that a photographer beyond camera range is covered even with no protectors.
TEST(MissionOutcome, OutOfRangeIsCovered) {
  MissionOutcomeAccumulator acc = make_accumulator();
  for (int k = 0; k <= 50; ++k) {
    ASSERT_TRUE(acc.add_tick(k / 10.0, {-25.0, 0.0}, kVip, {}).ok());  // 35 m > 30 m range
  }
  const MissionOutcome& out = acc.outcome();
  EXPECT_FALSE(out.failed);
  EXPECT_DOUBLE_EQ(out.covered_fraction, 1.0);
  EXPECT_DOUBLE_EQ(out.in_range_time_s, 0.0);
  EXPECT_EQ(out.max_los_clearance_m, -std::numeric_limits<double>::infinity());
}

// Tests that the best line-of-sight clearance and closest approach are reported.
TEST(MissionOutcome, ReportsClearanceAndSeparation) {
  MissionOutcomeAccumulator acc = make_accumulator();
  const std::vector<Eigen::Vector2d> first = {{5.0, 3.0}};   // clearance 2 m, 3 m from the line
  const std::vector<Eigen::Vector2d> second = {{5.0, 0.5}};  // clearance -0.5 m
  ASSERT_TRUE(acc.add_tick(0.0, kPhotographer, kVip, first).ok());
  ASSERT_TRUE(acc.add_tick(0.5, kPhotographer, kVip, second).ok());
  EXPECT_DOUBLE_EQ(acc.outcome().max_los_clearance_m, 2.0);
  // Closest pair: protector (5,3) and photographer or VIP: sqrt(25+9) = 5.83; (5,0.5): sqrt(25.25) = 5.02.
  EXPECT_NEAR(acc.outcome().min_separation_m, std::sqrt(25.25), 1e-12);
}

// Tests that a protector touching the VIP is a collision failure, counted once while it stays in contact.
TEST(MissionOutcome, CollisionIsFailureCountedOncePerContact) {
  MissionOutcomeAccumulator acc = make_accumulator();
  for (int k = 0; k <= 40; ++k) {
    // The protector sits 0.5 m from the VIP for ticks 20..24, then 0.5 m again at 30.
    const bool touching = (k >= 20 && k < 25) || k == 30;
    const std::vector<Eigen::Vector2d> protectors = {touching ? Eigen::Vector2d(9.5, 0.0) : kBlocking};
    ASSERT_TRUE(acc.add_tick(k / 10.0, kPhotographer, kVip, protectors).ok());
  }
  const MissionOutcome& out = acc.outcome();
  EXPECT_TRUE(out.failed);
  EXPECT_DOUBLE_EQ(*out.first_collision_s, 2.0);
  EXPECT_DOUBLE_EQ(*out.first_failure_s, 2.0);
  EXPECT_EQ(out.collision_count, 2u);
  EXPECT_DOUBLE_EQ(out.min_separation_m, 0.5);
  EXPECT_FALSE(out.first_exposure_failure_s.has_value());  // the protector at (9.5,0) still blocks
}

// Tests collisions_fail = false (the paper's scoring): the same contacts are counted, but do not fail.
TEST(MissionOutcome, UnscoredCollisionsAreCountedButDoNotFail) {
  MissionOutcomeParams params;
  params.collisions_fail = false;
  MissionOutcomeAccumulator acc = make_accumulator(params);
  for (int k = 0; k <= 40; ++k) {
    const bool touching = (k >= 20 && k < 25) || k == 30;
    const std::vector<Eigen::Vector2d> protectors = {touching ? Eigen::Vector2d(9.5, 0.0) : kBlocking};
    ASSERT_TRUE(acc.add_tick(k / 10.0, kPhotographer, kVip, protectors).ok());
  }
  const MissionOutcome& out = acc.outcome();
  EXPECT_FALSE(out.failed);
  EXPECT_FALSE(out.first_failure_s.has_value());
  EXPECT_DOUBLE_EQ(*out.first_collision_s, 2.0);
  EXPECT_EQ(out.collision_count, 2u);
  EXPECT_DOUBLE_EQ(out.min_separation_m, 0.5);
  // One pair touched twice: the VIP (index 1) and the protector (index 2).
  ASSERT_EQ(out.collided_pairs.size(), 1u);
  EXPECT_EQ(out.collided_pairs[0], std::make_pair(std::size_t{1}, std::size_t{2}));
}

// Tests failure_kind(): what failed first, picture or collision, and that an unscored collision is no kind.
TEST(MissionOutcome, FailureKindNamesWhatFailedFirst) {
  for (const bool scored : {true, false}) {
    MissionOutcomeParams params;
    params.collisions_fail = scored;
    MissionOutcomeAccumulator acc = make_accumulator(params);
    for (int k = 0; k <= 60; ++k) {
      // Touching the VIP at tick 20, then off the line of sight from tick 30: a picture at 5.0 s.
      const Eigen::Vector2d p = k == 20   ? Eigen::Vector2d(9.5, 0.0)
                                : k >= 30 ? Eigen::Vector2d(5, 5)
                                          : kBlocking;
      const std::vector<Eigen::Vector2d> protectors = {p};
      ASSERT_TRUE(acc.add_tick(k / 10.0, kPhotographer, kVip, protectors).ok());
    }
    EXPECT_STREQ(failure_kind(acc.outcome()), scored ? "collision" : "picture");
    EXPECT_DOUBLE_EQ(*acc.outcome().first_failure_s, scored ? 2.0 : 5.0);
  }
  MissionOutcomeAccumulator calm = make_accumulator();
  const std::vector<Eigen::Vector2d> blocking = {kBlocking};
  ASSERT_TRUE(calm.add_tick(0.0, kPhotographer, kVip, blocking).ok());
  ASSERT_TRUE(calm.add_tick(0.1, kPhotographer, kVip, blocking).ok());
  EXPECT_STREQ(failure_kind(calm.outcome()), "");
}

// Tests that another (non-formation) vehicle can collide, but does not block the line of sight.
TEST(MissionOutcome, OtherVehiclesCollideButDoNotBlock) {
  MissionOutcomeAccumulator acc = make_accumulator();
  const std::vector<Eigen::Vector2d> others = {{5.0, 0.0}};  // on the line of sight
  for (int k = 0; k <= 30; ++k) {
    ASSERT_TRUE(acc.add_tick(k / 10.0, kPhotographer, kVip, {}, others).ok());
  }
  EXPECT_TRUE(acc.outcome().failed);
  EXPECT_DOUBLE_EQ(*acc.outcome().first_exposure_failure_s, 2.0);
  EXPECT_EQ(acc.outcome().collision_count, 0u);
  const std::vector<Eigen::Vector2d> close_other = {{0.3, 0.4}};  // 0.5 m from the photographer
  ASSERT_TRUE(acc.add_tick(3.1, kPhotographer, kVip, {}, close_other).ok());
  EXPECT_EQ(acc.outcome().collision_count, 1u);
  EXPECT_DOUBLE_EQ(*acc.outcome().first_collision_s, 3.1);
  EXPECT_DOUBLE_EQ(*acc.outcome().first_failure_s, 2.0);
}

// Tests that a tick not after the previous one is rejected and leaves the outcome unchanged.
TEST(MissionOutcome, NonIncreasingTimeIsRejected) {
  MissionOutcomeAccumulator acc = make_accumulator();
  ASSERT_TRUE(acc.add_tick(1.0, kPhotographer, kVip, {}).ok());
  GeometryStatus status = acc.add_tick(1.0, kPhotographer, kVip, {});
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.message(), "mission outcome tick at t 1 s is not after the previous tick at 1 s");
  EXPECT_EQ(acc.outcome().ticks, 1u);
}

// Tests that a NaN position is rejected.
TEST(MissionOutcome, NonFiniteTickIsRejected) {
  MissionOutcomeAccumulator acc = make_accumulator();
  EXPECT_FALSE(acc.add_tick(0.0, {std::nan(""), 0.0}, kVip, {}).ok());
  EXPECT_EQ(acc.outcome().ticks, 0u);
}

// Tests that a non-positive camera range is rejected with its range.
TEST(MissionOutcome, BadParamsAreRejected) {
  MissionOutcomeParams params;
  params.camera_range_m = 0.0;
  auto created = MissionOutcomeAccumulator::create(params);
  ASSERT_FALSE(created.ok());
  EXPECT_EQ(created.error(), "mission outcome camera_range_m 0 must be in (0, 1000000]");
}

}  // namespace
}  // namespace flotilla::algorithms
