#include "hal/surface_guidance.h"

#include <cmath>

#include <gtest/gtest.h>

namespace flotilla::hal {
namespace {

constexpr double kDt = 0.1;

Pose at(double x, double y, double heading_rad) {
  Pose p;
  p.position = {x, y, 0.0};
  p.heading_rad = heading_rad;
  return p;
}

SurgeYawCommand command_of(const GuidanceOutput& out) {
  return std::get<SurgeYawCommand>(out.command);
}

// Tests that a far target dead ahead gives cruise speed and no yaw.
TEST(SurfaceGuidance, FarTargetAheadCruisesStraight) {
  SurfaceGuidance g;
  const GuidanceOutput out = g.update(at(0, 0, 0), {100, 0, 0}, 1.0, kDt);
  EXPECT_FALSE(out.arrived);
  EXPECT_DOUBLE_EQ(out.distance_m, 100.0);
  EXPECT_DOUBLE_EQ(command_of(out).surge_mps, g.params().cruise_speed_mps);
  EXPECT_DOUBLE_EQ(command_of(out).yaw_rate_rps, 0.0);
}

// Tests that a target to the left (north of an east-heading boat) gives a positive (CCW) yaw rate.
TEST(SurfaceGuidance, TargetLeftTurnsCounterClockwise) {
  SurfaceGuidance g;
  EXPECT_GT(command_of(g.update(at(0, 0, 0), {20, 20, 0}, 1.0, kDt)).yaw_rate_rps, 0.0);
  SurfaceGuidance h;
  EXPECT_LT(command_of(h.update(at(0, 0, 0), {20, -20, 0}, 1.0, kDt)).yaw_rate_rps, 0.0);
}

// Tests that a target behind the boat drops the surge command to the minimum (turning) speed.
TEST(SurfaceGuidance, LargeHeadingErrorSlowsToMinimumSpeed) {
  SurfaceGuidance g;
  const SurgeYawCommand c = command_of(g.update(at(0, 0, 0), {-50, 1, 0}, 1.0, kDt));
  EXPECT_DOUBLE_EQ(c.surge_mps, g.params().min_speed_mps);
  EXPECT_GT(std::abs(c.yaw_rate_rps), 0.0);
}

// Tests that the surge command ramps down inside the slowdown radius.
TEST(SurfaceGuidance, SlowsNearTarget) {
  SurfaceGuidance g;
  const double r = g.params().slowdown_radius_m;
  const SurgeYawCommand c = command_of(g.update(at(0, 0, 0), {r / 2.0, 0, 0}, 0.1, kDt));
  EXPECT_NEAR(c.surge_mps, g.params().cruise_speed_mps / 2.0, 1e-12);
}

// Tests that within tolerance (horizontally; z is ignored) it reports arrival with a zero command.
TEST(SurfaceGuidance, WithinToleranceArrivesAndStops) {
  SurfaceGuidance g;
  const GuidanceOutput out = g.update(at(0, 0, 1.0), {0.6, 0.6, 50.0}, 1.0, kDt);
  EXPECT_TRUE(out.arrived);
  EXPECT_DOUBLE_EQ(command_of(out).surge_mps, 0.0);
  EXPECT_DOUBLE_EQ(command_of(out).yaw_rate_rps, 0.0);
}

// Tests that a boat pushed left of its leg steers back to the right of the straight bearing to the target.
TEST(SurfaceGuidance, CrossTrackErrorSteersBackToLeg) {
  SurfaceGuidance g;
  (void)g.update(at(0, 0, 0), {100, 0, 0}, 1.0, kDt);  // leg from the origin along +x
  (void)g.update(at(10, 3, 0), {100, 0, 0}, 1.0, kDt);
  EXPECT_NEAR(g.cross_track_m(), 3.0, 1e-12);
  const double bearing_to_target = std::atan2(-3.0, 90.0);
  EXPECT_LT(g.desired_heading_rad(), bearing_to_target - 0.2);  // aims at the leg, not at the target
}

// Tests that a persistent cross-track error builds the integral correction (counters a steady current).
TEST(SurfaceGuidance, IntegralCrossTrackGrowsWithPersistentError) {
  SurfaceGuidance g;
  (void)g.update(at(0, 0, 0), {100, 0, 0}, 1.0, kDt);
  (void)g.update(at(10, 1, 0), {100, 0, 0}, 1.0, kDt);
  const double first = g.desired_heading_rad();
  for (int i = 0; i < 200; ++i) (void)g.update(at(10, 1, 0), {100, 0, 0}, 1.0, kDt);
  EXPECT_LT(g.desired_heading_rad(), first - 0.05);
}

// Tests that the yaw command never exceeds what the hull can do at the commanded speed (speed / radius).
TEST(SurfaceGuidance, YawCommandRespectsTurnRadius) {
  SurfaceGuidanceParams p;
  p.min_turn_radius_m = 2.0;
  SurfaceGuidance g(p);
  const SurgeYawCommand c = command_of(g.update(at(0, 0, 0), {-40, 30, 0}, 1.0, kDt));
  EXPECT_LE(std::abs(c.yaw_rate_rps), c.surge_mps / 2.0 + 1e-12);
}

// Tests that a target inside the turning circle makes the boat go straight first instead of orbiting it.
TEST(SurfaceGuidance, TargetInsideTurningCircleGoesStraight) {
  SurfaceGuidanceParams p;
  p.min_turn_radius_m = 3.0;
  SurfaceGuidance g(p);
  // Heading east; the left turning circle is centred at (0, 3); the target (0, 2) is inside it.
  EXPECT_DOUBLE_EQ(command_of(g.update(at(0, 0, 0), {0, 2, 0}, 0.5, kDt)).yaw_rate_rps, 0.0);
}

// Tests that moving the target by more than the threshold starts a new leg from the boat's position.
TEST(SurfaceGuidance, NewTargetStartsNewLeg) {
  SurfaceGuidance g;
  (void)g.update(at(0, 0, 0), {100, 0, 0}, 1.0, kDt);
  (void)g.update(at(10, 3, 0), {10, 100, 0}, 1.0, kDt);
  EXPECT_NEAR(g.cross_track_m(), 0.0, 1e-12);
}

// A unicycle boat (surge along the heading, yaw rate) chasing a target that moves east at @p speed_mps along
// y = 0 from x = 0, started on it; returns how far behind it the boat is after 60 s.
double lag_after_a_minute(bool follow, double speed_mps) {
  SurfaceGuidance g;
  Pose boat = at(0, 0, 0);
  const Eigen::Vector3d velocity(speed_mps, 0, 0);
  for (int k = 0; k < 600; ++k) {
    const Position target = static_cast<double>(k) * kDt * velocity;
    const GuidanceOutput out =
        follow ? g.follow(boat, target, velocity, 1.0, kDt) : g.update(boat, target, 1.0, kDt);
    const SurgeYawCommand c = command_of(out);
    boat.heading_rad += c.yaw_rate_rps * kDt;
    boat.position +=
        c.surge_mps * kDt * Eigen::Vector3d(std::cos(boat.heading_rad), std::sin(boat.heading_rad), 0);
  }
  return 60.0 * speed_mps - boat.position.x();
}

// Tests that follow() keeps station on a target moving at 0.6 m/s, where update(), made for still targets,
// settles about slowdown_radius / cruise_speed * 0.6 = 2.4 m behind it.
TEST(SurfaceGuidance, FollowKeepsStationOnAMovingTarget) {
  EXPECT_LT(std::abs(lag_after_a_minute(/* follow = */ true, 0.6)), 0.2);
  EXPECT_GT(lag_after_a_minute(/* follow = */ false, 0.6), 2.0);
}

// Tests that follow() rides along with a target slower than steerage way (min_speed_mps) instead of
// reaching it, stopping and starting again: on the target, aligned, it surges at the target's speed.
TEST(SurfaceGuidance, FollowMatchesATargetSlowerThanSteerageWay) {
  SurfaceGuidance g;
  const GuidanceOutput out = g.follow(at(0, 0, 0), {0, 0, 0}, {0.2, 0, 0}, 1.0, kDt);
  EXPECT_TRUE(out.arrived);
  EXPECT_NEAR(command_of(out).surge_mps, 0.2, 1e-12);
  EXPECT_LT(lag_after_a_minute(/* follow = */ true, 0.2), 0.2);
}

// Tests that a boat ahead of a target moving its way slows down and lets it catch up, without coming about.
TEST(SurfaceGuidance, FollowAheadOfTheTargetSlowsWithoutTurning) {
  SurfaceGuidance g;
  const SurgeYawCommand c = command_of(g.follow(at(1.5, 0, 0), {0, 0, 0}, {0.6, 0, 0}, 1.0, kDt));
  EXPECT_LT(c.surge_mps, 0.6);
  EXPECT_GT(c.surge_mps, 0.0);
  EXPECT_DOUBLE_EQ(c.yaw_rate_rps, 0.0);
}

// Tests that a boat facing away from a moving target keeps steerage way while it comes about.
TEST(SurfaceGuidance, FollowKeepsSteerageWayToTurn) {
  SurfaceGuidance g;
  const SurgeYawCommand c = command_of(g.follow(at(0, 0, 0), {-3, 0, 0}, {-0.3, 0, 0}, 1.0, kDt));
  EXPECT_DOUBLE_EQ(c.surge_mps, g.params().min_speed_mps);
  EXPECT_GT(std::abs(c.yaw_rate_rps), 0.0);
}

// Tests that follow() of a target slower than still_target_mps is update(): the same command and state.
TEST(SurfaceGuidance, FollowOfAStillTargetIsUpdate) {
  SurfaceGuidance g, h;
  for (int k = 0; k < 5; ++k) {
    const Pose boat = at(0.3 * k, 0.1 * k, 0.05 * k);
    const SurgeYawCommand a = command_of(g.follow(boat, {20, 5, 0}, {0.01, 0, 0}, 1.0, kDt));
    const SurgeYawCommand b = command_of(h.update(boat, {20, 5, 0}, 1.0, kDt));
    EXPECT_DOUBLE_EQ(a.surge_mps, b.surge_mps);
    EXPECT_DOUBLE_EQ(a.yaw_rate_rps, b.yaw_rate_rps);
  }
}

}  // namespace
}  // namespace flotilla::hal
