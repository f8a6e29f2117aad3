// CollisionAvoider: crafted cases, then kinematic runs with GPS-like noise on the positions.
#include "algorithms/collision_avoidance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <utility>

namespace flotilla::algorithms {
namespace {

// Closest distance from @p c to the ray from @p from through @p to.
double ray_miss(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const Eigen::Vector2d& c) {
  const Eigen::Vector2d dir = (to - from).normalized();
  const double along = std::max(0.0, (c - from).dot(dir));
  return (from + along * dir - c).norm();
}

// Tests that with nothing in the way the goal itself is returned.
TEST(CollisionAvoider, ClearPathGoesStraightToTheGoal) {
  CollisionAvoider avoider;
  const std::vector<KeepOut> others = {{{0.0, 5.0}, 1.5, {0.0, 0.0}}};  // off to the side
  const SteerDecision d = avoider.steer(0.0, {0.0, 0.0}, {10.0, 0.0}, others);
  EXPECT_FALSE(d.detour);
  EXPECT_TRUE(d.safe);
  EXPECT_EQ(d.target_m, Eigen::Vector2d(10.0, 0.0));
}

// Tests that an obstacle dead ahead is passed to starboard with at least its radius of clearance.
TEST(CollisionAvoider, ObstacleDeadAheadIsPassedToStarboard) {
  CollisionAvoider avoider;
  const Eigen::Vector2d own(0.0, 0.0), obstacle(3.0, 0.0);
  const SteerDecision d = avoider.steer(0.0, own, {10.0, 0.0}, {{obstacle, 1.5, {0.0, 0.0}}});
  EXPECT_TRUE(d.detour);
  EXPECT_TRUE(d.safe);
  EXPECT_LT(d.heading_rad, 0.0);  // right of the goal bearing (east)
  EXPECT_GE(ray_miss(own, d.target_m, obstacle), 1.5 - 1e-9);
  EXPECT_NEAR((d.target_m - own).norm(), CollisionAvoiderParams{}.lead_m, 1e-9);
}

// Tests KeepOut::horizon_s: an obstacle 6 m ahead (4.5 m to its disk, 4.5 s at 1 m/s) is beyond the
// default 4 s look-ahead, so the way is taken straight; with its own 8 s horizon it is passed, and the
// other obstacle keeps the avoider's horizon.
TEST(CollisionAvoider, AKeepOutsOwnHorizonLooksFurtherForItAlone) {
  const Eigen::Vector2d own(0.0, 0.0), goal(20.0, 0.0);
  KeepOut far_ahead{{6.0, 0.0}, 1.5, {0.0, 0.0}};
  CollisionAvoider avoider;
  EXPECT_FALSE(avoider.steer(0.0, own, goal, {far_ahead}).detour);
  far_ahead.horizon_s = 8.0;
  const SteerDecision d = avoider.steer(0.0, own, goal, {far_ahead});
  EXPECT_TRUE(d.detour);
  EXPECT_GE(ray_miss(own, d.target_m, far_ahead.centre_m), 1.5 - 1e-9);
  // A second obstacle as far ahead on the other heading still counts for 4 s only.
  CollisionAvoider other;
  const KeepOut near_default{{6.0, 0.0}, 1.5, {0.0, 0.0}};
  const KeepOut long_off_course{{0.0, 30.0}, 1.5, {0.0, 0.0}, 0.0, 8.0};
  EXPECT_FALSE(other.steer(0.0, own, goal, {near_default, long_off_course}).detour);
}

// Tests that lead_to_goal puts a detour's target as far along the chosen heading as the goal is, on the same
// heading as without it, and never nearer than lead_m.
TEST(CollisionAvoider, LeadToGoalPutsTheDetourTargetAsFarAsTheGoal) {
  CollisionAvoiderParams far_params;
  far_params.lead_to_goal = true;
  const Eigen::Vector2d own(0.0, 0.0), obstacle(3.0, 0.0);
  const std::vector<KeepOut> others = {{obstacle, 1.5, {0.0, 0.0}}};
  CollisionAvoider plain, far(far_params);
  const SteerDecision near_d = plain.steer(0.0, own, {10.0, 0.0}, others);
  const SteerDecision far_d = far.steer(0.0, own, {10.0, 0.0}, others);
  ASSERT_TRUE(far_d.detour);
  EXPECT_NEAR(far_d.heading_rad, near_d.heading_rad, 1e-12);
  EXPECT_NEAR((far_d.target_m - own).norm(), 10.0, 1e-9);
  EXPECT_GE(ray_miss(own, far_d.target_m, obstacle), 1.5 - 1e-9);
  // A goal nearer than lead_m: the detour target stays lead_m ahead.
  CollisionAvoider near_goal(far_params);
  const SteerDecision short_d = near_goal.steer(0.0, own, {2.5, 0.0}, {{{1.5, 0.0}, 1.0, {0.0, 0.0}}});
  ASSERT_TRUE(short_d.detour);
  EXPECT_NEAR((short_d.target_m - own).norm(), CollisionAvoiderParams{}.lead_m, 1e-9);
}

// Tests that a goal the obstacle is sitting on is pulled onto the keep-out rim, on the goal's side.
TEST(CollisionAvoider, GoalInsideAKeepOutMovesToItsRim) {
  CollisionAvoider avoider;
  const SteerDecision d = avoider.steer(0.0, {0.0, 0.0}, {10.0, 0.5}, {{{10.0, 0.0}, 1.5, {0.0, 0.0}}});
  EXPECT_FALSE(d.detour);
  EXPECT_NEAR((d.target_m - Eigen::Vector2d(10.0, 0.0)).norm(), 1.5, 1e-9);
  EXPECT_GT(d.target_m.y(), 0.0);
}

// Tests that a vehicle inside a keep-out disk steers to increase its distance, and says it is not safe.
TEST(CollisionAvoider, InsideAKeepOutMovesOut) {
  CollisionAvoider avoider;
  const Eigen::Vector2d own(0.0, 0.0), obstacle(0.5, 0.0);
  const SteerDecision d = avoider.steer(0.0, own, {10.0, 0.0}, {{obstacle, 1.5, {0.0, 0.0}}});
  EXPECT_TRUE(d.detour);
  EXPECT_FALSE(d.safe);
  EXPECT_GT((d.target_m - obstacle).norm(), (own - obstacle).norm() + 1.0);
}

// Tests that close to the goal the avoider stands down (settling into a slot next to a neighbour).
TEST(CollisionAvoider, SettlingOnTheGoalIgnoresNeighbours) {
  CollisionAvoider avoider;
  const Eigen::Vector2d goal(1.5, 0.0);
  const SteerDecision d =
      avoider.steer(0.0, {0.0, 0.0}, goal, {{{0.8, 0.9}, 1.0, {0.0, 0.0}}});  // in the way
  EXPECT_FALSE(d.detour);
  EXPECT_EQ(d.target_m, goal);
}

// Tests that an obstacle behind, or one the vehicle is moving away from, causes no detour.
TEST(CollisionAvoider, ObstacleBehindIsIgnored) {
  CollisionAvoider avoider;
  const SteerDecision d = avoider.steer(0.0, {0.0, 0.0}, {10.0, 0.0}, {{{-1.6, 0.0}, 1.5, {0.0, 0.0}}});
  EXPECT_FALSE(d.detour);
}

// Tests that invalid disks (non-finite, non-positive radius) are ignored rather than poisoning the result.
TEST(CollisionAvoider, InvalidKeepOutsAreIgnored) {
  CollisionAvoider avoider;
  const double nan = std::nan("");
  const std::vector<KeepOut> others = {
      {{3.0, 0.0}, 0.0, {0.0, 0.0}}, {{nan, 0.0}, 1.5, {0.0, 0.0}}, {{3.0, 0.0}, 1.5, {nan, 0.0}}};
  const SteerDecision d = avoider.steer(0.0, {0.0, 0.0}, {10.0, 0.0}, others);
  EXPECT_FALSE(d.detour);
  EXPECT_TRUE(d.target_m.allFinite());
}

// A point vehicle moving at 1 m/s toward where the avoider says, seeing its own and the others' positions
// with white noise (sigma per axis), as the formation sees GPS fixes.
struct Walker {
  Eigen::Vector2d position;
  Eigen::Vector2d goal;
  CollisionAvoider avoider;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

// Tests that a vehicle crossing a static obstacle that sits on its path never comes within 1 m of it
// (keep-out 1.5 m), over 200 noisy runs: the committed detour does not flip with the noise.
TEST(CollisionAvoider, NoisyPassAroundAStaticObstacleKeepsClear) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  double worst = 1e9;
  for (int run = 0; run < 200; ++run) {
    Walker w{{-8.0, noise(rng)}, {8.0, 0.0}, CollisionAvoider{}};
    const Eigen::Vector2d obstacle(0.0, 0.0);
    for (int k = 0; k < 300 && (w.position - w.goal).norm() > 0.5; ++k) {
      const double t = 0.1 * k;
      const Eigen::Vector2d seen(w.position.x() + noise(rng), w.position.y() + noise(rng));
      const Eigen::Vector2d seen_obstacle(noise(rng), noise(rng));
      const SteerDecision d = w.avoider.steer(t, seen, w.goal, {{seen_obstacle, 1.5, {0.0, 0.0}}});
      const Eigen::Vector2d step = d.target_m - seen;
      if (step.norm() > 1e-9) w.position += 0.1 * step.normalized();
      worst = std::min(worst, (w.position - obstacle).norm());
    }
    EXPECT_LT((w.position - w.goal).norm(), 0.6) << "run " << run << " never got there";
  }
  std::printf("closest approach over 200 noisy runs: %.2f m (keep-out 1.5 m)\n", worst);
  EXPECT_GE(worst, 1.0);
}

// Tests that two vehicles meeting head-on, each avoiding the other on noisy positions and velocities, keep
// more than 0.75 m apart (keep-out 1.5 m; a collision is 0.5 m), and both reach their goals.
TEST(CollisionAvoider, HeadOnPairPassesClear) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.3);
  double worst = 1e9;
  for (int run = 0; run < 200; ++run) {
    Walker a{{-8.0, 0.1 * noise(rng)}, {8.0, 0.0}, CollisionAvoider{}};
    Walker b{{8.0, 0.1 * noise(rng)}, {-8.0, 0.0}, CollisionAvoider{}};
    for (int k = 0; k < 400; ++k) {
      const double t = 0.1 * k;
      auto seen = [&](const Eigen::Vector2d& p) {
        return Eigen::Vector2d(p.x() + noise(rng), p.y() + noise(rng));
      };
      const Eigen::Vector2d sa = seen(a.position), sb = seen(b.position);
      const SteerDecision da = a.avoider.steer(t, sa, a.goal, {{sb, 1.5, b.velocity}});
      const SteerDecision db = b.avoider.steer(t, sb, b.goal, {{sa, 1.5, a.velocity}});
      for (auto [w, d, s] : {std::tuple{&a, &da, sa}, std::tuple{&b, &db, sb}}) {
        const Eigen::Vector2d step = d->target_m - s;
        w->velocity = (w->position - w->goal).norm() > 0.5 && step.norm() > 1e-9
                          ? Eigen::Vector2d(step.normalized())
                          : Eigen::Vector2d::Zero();
        w->position += 0.1 * w->velocity;
      }
      worst = std::min(worst, (a.position - b.position).norm());
    }
    EXPECT_LT((a.position - a.goal).norm(), 0.6) << "run " << run;
    EXPECT_LT((b.position - b.goal).norm(), 0.6) << "run " << run;
  }
  std::printf("closest approach of head-on pairs over 200 noisy runs: %.2f m (keep-out 1.5 m)\n", worst);
  EXPECT_GE(worst, 0.75);  // collision distance 0.5 m, plus margin
}

// A boat that cannot turn on the spot: it turns toward the point it is given at 0.4 m/s on a circle of
// radius 2 m (the avoider below assumes 2.5 m, to be safe), goes at 1 m/s once it points there, and stops
// within 0.3 m of it.
struct ToyBoat {
  Eigen::Vector2d position_m;
  double heading_rad = 0.0;
  double speed_mps = 0.0;

  void step(const Eigen::Vector2d& target_m, double dt_s) {
    const Eigen::Vector2d to = target_m - position_m;
    if (to.norm() < 0.3) {
      speed_mps = 0;
      return;
    }
    const double error = std::remainder(std::atan2(to.y(), to.x()) - heading_rad, 2 * M_PI);
    const double max_turn = 0.4 / 2.0 * dt_s;
    heading_rad += std::clamp(error, -max_turn, max_turn);
    speed_mps = std::abs(error) > max_turn ? 0.4 : 1.0;
    position_m += speed_mps * dt_s * Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad));
  }
};

// Closest approach to the VIP at the origin of a ToyBoat at rest at (-1.9, -1.9) facing east, steered to
// (-2, 0) for 60 s, and its final distance from that goal; with or without the turning model.
std::pair<double, double> come_about_past_the_vip(bool turning_model) {
  CollisionAvoiderParams params;
  params.turn_radius_m = turning_model ? 2.5 : 0.0;
  CollisionAvoider avoider(params);
  KeepOut vip{{0.0, 0.0}, 1.5, {0.0, 0.0}};
  vip.settle_radius_m = 1.5;  // the VIP is avoided while settling too
  const Eigen::Vector2d goal(-2.0, 0.0);
  ToyBoat boat{{-1.9, -1.9}};
  double closest = boat.position_m.norm();
  for (int k = 0; k < 600; ++k) {
    const std::optional<OwnMotion> motion =
        turning_model ? std::optional<OwnMotion>(OwnMotion{boat.heading_rad, boat.speed_mps}) : std::nullopt;
    boat.step(avoider.steer(k * 0.1, boat.position_m, goal, {vip}, motion).target_m, 0.1);
    closest = std::min(closest, boat.position_m.norm());
  }
  return {closest, (boat.position_m - goal).norm()};
}

// Tests the turning model on the collision that made it (docs/PAPER.md, "Why the boat protectors collide"):
// a boat facing away from a goal beside the VIP comes about on a circle that sweeps across the VIP. Straight
// lines see a clear path and let it pass within a metre; the turning model keeps it clear (it comes about
// the long way, round the VIP) and still arrives.
TEST(CollisionAvoider, TurningModelKeepsABoatComingAboutClearOfTheVip) {
  const auto [straight_closest, straight_left] = come_about_past_the_vip(false);
  EXPECT_LT(straight_closest, 1.0) << "the straight-line model should miss the sweep";
  const auto [turning_closest, turning_left] = come_about_past_the_vip(true);
  EXPECT_GE(turning_closest, 1.2);
  EXPECT_LT(turning_left, 1.0);
}

// Tests that a boat with no turn left that keeps it clear stops rather than turn into the VIP.
TEST(CollisionAvoider, TurningModelStopsWhenNoTurnIsSafe) {
  CollisionAvoiderParams params;
  params.turn_radius_m = 2.5;
  CollisionAvoider avoider(params);
  // Heading east at 1 m/s, the VIP 1.9 m ahead: every turn on a 2.5 m circle passes within 1.5 m of it.
  const KeepOut vip{{1.9, 0.0}, 1.5, {0.0, 0.0}};
  const SteerDecision d = avoider.steer(0.0, {0.0, 0.0}, {4.0, 0.0}, {vip}, OwnMotion{0.0, 1.0});
  EXPECT_TRUE(d.detour);
  EXPECT_EQ(d.target_m, Eigen::Vector2d(0.0, 0.0));
}

// Tests may_stop=false: in the same spot the boat never stops; it takes the turn that keeps clearest.
TEST(CollisionAvoider, TurningModelWithoutStopTurnsAnyway) {
  CollisionAvoiderParams params;
  params.turn_radius_m = 2.5;
  params.may_stop = false;
  CollisionAvoider avoider(params);
  const KeepOut vip{{1.9, 0.0}, 1.5, {0.0, 0.0}};
  const SteerDecision d = avoider.steer(0.0, {0.0, 0.0}, {4.0, 0.0}, {vip}, OwnMotion{0.0, 1.0});
  EXPECT_TRUE(d.detour);
  EXPECT_FALSE(d.safe);
  EXPECT_GT((d.target_m - Eigen::Vector2d(0.0, 0.0)).norm(), 1.0);
}

}  // namespace
}  // namespace flotilla::algorithms
