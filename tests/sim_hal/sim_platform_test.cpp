#include "sim_hal/sim_platform.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace flotilla::sim {
namespace {

// One closed-loop run: a daemon-like loop calling sense() then move_to() at `loop_hz` in virtual time.
struct LoopRun {
  double arrival_s = -1.0;            // first tick move_to reported kArrived, or -1
  double max_cross_track_m = 0.0;     // of the TRUE path from the straight start-target line
  std::vector<Eigen::Vector3d> path;  // true position every 0.1 s of virtual time
  hal::Position final_true = hal::Position::Zero();
};

std::unique_ptr<SimPlatform> make(const SimConfig& c) {
  auto p = SimPlatform::create(c);
  if (!p.ok()) ADD_FAILURE() << p.error();
  return std::move(p).value();
}

LoopRun fly(SimPlatform& p, const hal::Position& target, double tolerance_m, double loop_hz,
            double duration_s, bool stop_on_arrival = true) {
  LoopRun r;
  const Eigen::Vector2d a = p.true_pose_now().position.head<2>();
  const Eigen::Vector2d d = (target.head<2>() - a).normalized();
  const auto ticks = static_cast<int64_t>(std::llround(duration_s * loop_hz));
  const auto per_sample = static_cast<int64_t>(std::llround(loop_hz / 10.0));
  p.sense(0.0);
  for (int64_t i = 0; i <= ticks; ++i) {
    const double t = static_cast<double>(i) / loop_hz;
    p.sense(t);
    const Eigen::Vector2d rel = p.true_pose_now().position.head<2>() - a;
    r.max_cross_track_m = std::max(r.max_cross_track_m, std::abs(d.x() * rel.y() - d.y() * rel.x()));
    if (i % per_sample == 0) r.path.push_back(p.true_pose_now().position);
    if (p.move_to(target, tolerance_m) == hal::MoveStatus::kArrived && r.arrival_s < 0.0) {
      r.arrival_s = t;
      if (stop_on_arrival) break;
    }
  }
  r.final_true = p.true_pose_now().position;
  return r;
}

double max_path_difference(const LoopRun& a, const LoopRun& b) {
  EXPECT_EQ(a.path.size(), b.path.size());
  double m = 0.0;
  for (size_t i = 0; i < std::min(a.path.size(), b.path.size()); ++i)
    m = std::max(m, (a.path[i] - b.path[i]).norm());
  return m;
}

SimConfig noisy_boat(uint64_t seed) {
  SimConfig c;
  c.seed = seed;
  c.environment.current_mps = {0.1, 0.2};
  c.environment.wind_mps = {3.0, -2.0};
  c.environment.gust_sigma_mps = 2.0;
  c.sensors.gps_sigma_m = 0.5;
  return c;
}

// Tests that the default config builds a boat platform called "sim" that reports OK.
TEST(SimPlatform, DefaultBuildsBoat) {
  auto p = make(SimConfig{});
  EXPECT_EQ(p->name(), "sim");
  EXPECT_EQ(p->kind(), hal::MotionKind::kSurface);
  EXPECT_EQ(p->status(), hal::kStatusOk);
}

// Tests that an invalid config is refused with the validation message.
TEST(SimPlatform, CreateRejectsInvalidConfig) {
  SimConfig c;
  c.model = "submarine";
  auto p = SimPlatform::create(c);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error(), "sim.model: unknown model 'submarine' (known: boat, quadcopter)");
}

// Tests that a boat commanded along a straight line in still water arrives within tolerance, staying on the
// line.
TEST(SimPlatform, BoatArrivesInStillWater) {
  auto p = make(SimConfig{});
  const LoopRun r = fly(*p, {50.0, 0.0, 0.0}, 1.0, 10.0, 120.0);
  ASSERT_GT(r.arrival_s, 0.0);
  EXPECT_LT(r.arrival_s, 50.0 / 1.5 + 15.0);
  // The estimate is within 1 m; the truth within 1 m plus a few GPS sigmas (0.3 m).
  EXPECT_LT((r.final_true - hal::Position(50.0, 0.0, 0.0)).norm(), 2.0);
  EXPECT_LT(r.max_cross_track_m, 1.0);
}

// Tests that a cross current pushes the boat off the line, the controller crabs into it, and it still arrives
// with a bounded cross-track error.
TEST(SimPlatform, BoatCorrectsForCrossCurrent) {
  SimConfig c;
  c.environment.current_mps = {0.0, 0.5};  // northward, across an eastward leg
  auto p = make(c);
  std::vector<double> headings;
  LoopRun r;
  {
    const hal::Position target(80.0, 0.0, 0.0);
    p->sense(0.0);
    for (int i = 1; i <= 1500 && r.arrival_s < 0.0; ++i) {
      const double t = i * 0.1;
      p->sense(t);
      r.max_cross_track_m = std::max(r.max_cross_track_m, std::abs(p->true_pose_now().position.y()));
      if (t > 10.0) headings.push_back(p->true_pose_now().heading_rad);
      if (p->move_to(target, 1.0) == hal::MoveStatus::kArrived) r.arrival_s = t;
    }
  }
  ASSERT_GT(r.arrival_s, 0.0);
  EXPECT_GT(r.max_cross_track_m, 0.2);  // it was pushed off
  EXPECT_LT(r.max_cross_track_m, 3.0);  // and held near the line
  double mean_heading = 0.0;
  for (double h : headings) mean_heading += h / static_cast<double>(headings.size());
  // Crab angle about asin(0.5 / 1.5) = -0.34 rad: pointing south of east against the northward current.
  EXPECT_LT(mean_heading, -0.15);
}

// Tests that a boat sent to a target behind it turns around no tighter than its minimum radius (path
// curvature of the true track, still water) and still arrives.
TEST(SimPlatform, BoatTurnsAroundNoTighterThanMinimumRadius) {
  SimConfig c;
  c.boat.min_turn_radius_m = 4.0;
  auto p = make(c);
  const LoopRun r = fly(*p, {-10.0, 0.0, 0.0}, 1.0, 10.0, 120.0);
  ASSERT_GT(r.arrival_s, 0.0);
  double tightest_m = INFINITY;
  for (size_t i = 2; i < r.path.size(); ++i) {
    const Eigen::Vector2d a = r.path[i - 2].head<2>(), b = r.path[i - 1].head<2>(), d = r.path[i].head<2>();
    if ((b - a).norm() < 0.05 || (d - b).norm() < 0.05) continue;  // too slow to resolve curvature
    const double twice_area = std::abs((b - a).x() * (d - a).y() - (b - a).y() * (d - a).x());
    if (twice_area > 1e-12) {
      tightest_m =
          std::min(tightest_m, (b - a).norm() * (d - b).norm() * (a - d).norm() / (2.0 * twice_area));
    }
  }
  EXPECT_GE(tightest_m, 4.0 * 0.98);
  EXPECT_LT(tightest_m, 6.0);  // it did turn hard
}

// Tests that the quadcopter reaches a 3-D target.
TEST(SimPlatform, QuadcopterArrives) {
  SimConfig c;
  c.model = "quadcopter";
  auto p = make(c);
  EXPECT_EQ(p->kind(), hal::MotionKind::kHolonomic);
  const LoopRun r = fly(*p, {-30.0, 40.0, 10.0}, 1.0, 10.0, 60.0);
  ASSERT_GT(r.arrival_s, 0.0);
  EXPECT_LT((r.final_true - hal::Position(-30.0, 40.0, 10.0)).norm(), 2.0);
}

// Tests that with the same seed the true trajectory is the same whether sense() runs at 10 Hz or 100 Hz.
TEST(SimPlatform, TrajectoryIndependentOfLoopRate) {
  auto slow = make(noisy_boat(7));
  auto fast = make(noisy_boat(7));
  const LoopRun a = fly(*slow, {30.0, 25.0, 0.0}, 1.0, 10.0, 40.0, false);
  const LoopRun b = fly(*fast, {30.0, 25.0, 0.0}, 1.0, 100.0, 40.0, false);
  EXPECT_LT(max_path_difference(a, b), 1e-9);
  EXPECT_GT((a.path.back() - a.path.front()).norm(), 20.0);  // it really went somewhere
}

// Tests that advancing virtual time in large chunks gives the same trajectory as small steps.
TEST(SimPlatform, TrajectoryIndependentOfChunkSize) {
  auto small = make(noisy_boat(11));
  auto large = make(noisy_boat(11));
  const hal::Position target(-20.0, 35.0, 0.0);
  small->sense(0.0);
  large->sense(0.0);
  (void)small->move_to(target, 1.0);
  (void)large->move_to(target, 1.0);
  for (int chunk = 1; chunk <= 12; ++chunk) {
    const double t_end = chunk * 2.5;
    for (double t = t_end - 2.5 + 0.01; t <= t_end + 1e-9; t += 0.01) {
      small->sense(t);
      (void)small->move_to(target, 1.0);
    }
    large->sense(t_end);
    (void)large->move_to(target, 1.0);
    EXPECT_NEAR(small->sim_time_s(), large->sim_time_s(), 1e-9);
    EXPECT_LT((small->true_pose_now().position - large->true_pose_now().position).norm(), 1e-9) << t_end;
  }
  EXPECT_GT(large->true_pose_now().position.norm(), 20.0);
}

// Tests that different seeds give different trajectories (noise and gusts differ).
TEST(SimPlatform, DifferentSeedsDiffer) {
  auto a = make(noisy_boat(1));
  auto b = make(noisy_boat(2));
  const LoopRun ra = fly(*a, {30.0, 25.0, 0.0}, 1.0, 10.0, 20.0, false);
  const LoopRun rb = fly(*b, {30.0, 25.0, 0.0}, 1.0, 10.0, 20.0, false);
  EXPECT_GT(max_path_difference(ra, rb), 0.05);
}

// Tests that pose() is the noisy estimate while true_pose() is the truth, within a few sigmas.
TEST(SimPlatform, PoseIsNoisyEstimate) {
  SimConfig c;
  c.sensors.gps_sigma_m = 1.0;
  c.sensors.gps_bias_walk = 0.0;
  auto p = make(c);
  p->sense(0.0);
  p->sense(1.0);
  const double error_m = (p->pose().position - p->true_pose_now().position).norm();
  EXPECT_GT(error_m, 0.0);
  EXPECT_LT(error_m, 5.0);
}

// Tests that guidance steers on the estimate, like a real boat: with a large GPS bias it "arrives" where the
// estimate is on target, so the truth is off by the sensor error.
TEST(SimPlatform, GuidanceUsesEstimateNotTruth) {
  SimConfig c;
  c.sensors.gps_sigma_m = 0.0;
  c.sensors.gps_bias_walk = 0.5;
  c.sensors.gps_rate_hz = 50.0;
  auto p = make(c);
  const hal::Position target(40.0, 10.0, 0.0);
  const LoopRun r = fly(*p, target, 0.5, 10.0, 120.0);
  ASSERT_GT(r.arrival_s, 0.0);
  const hal::Position sensor_error = p->pose().position - p->true_pose_now().position;
  ASSERT_GT(sensor_error.head<2>().norm(), 1.5);  // the bias has grown well beyond the tolerance
  EXPECT_LT((p->pose().position - target).head<2>().norm(), 0.5);
  EXPECT_GT((p->true_pose_now().position - target).head<2>().norm(), 1.0);
}

// Tests that move_to rejects a non-finite target or negative tolerance without starting a move.
TEST(SimPlatform, MoveToRejectsBadInput) {
  auto p = make(SimConfig{});
  EXPECT_EQ(p->move_to({NAN, 0.0, 0.0}, 1.0), hal::MoveStatus::kError);
  EXPECT_EQ(p->move_to({1.0, 0.0, 0.0}, -1.0), hal::MoveStatus::kError);
  EXPECT_EQ(p->status() & hal::kStatusMoving, 0u);
}

// Tests that follow() of a target moving east at 0.5 m/s, called only every second, keeps the boat with
// it (the target is carried along between calls), where move_to() to the same points lags metres behind.
TEST(SimPlatform, FollowKeepsUpWithAMovingTarget) {
  const Eigen::Vector3d velocity(0.5, 0.0, 0.0);
  double gap_m[2] = {0.0, 0.0};
  for (int follow = 0; follow < 2; ++follow) {
    auto p = make(SimConfig{});
    p->sense(0.0);
    for (int i = 0; i <= 60; ++i) {
      const double t = static_cast<double>(i);
      p->sense(t);
      const hal::Position target = hal::Position(2.0, 0.0, 0.0) + t * velocity;
      if (follow) {
        EXPECT_NE(p->follow(target, velocity, 1.0), hal::MoveStatus::kError);
      } else {
        EXPECT_NE(p->move_to(target, 1.0), hal::MoveStatus::kError);
      }
      gap_m[follow] = (target - p->true_pose_now().position).norm();
    }
  }
  EXPECT_LT(gap_m[1], 1.0);
  EXPECT_GT(gap_m[0], 1.5);
}

// Tests that follow() refuses a non-finite velocity like a bad target.
TEST(SimPlatform, FollowRejectsBadVelocity) {
  auto p = make(SimConfig{});
  EXPECT_EQ(p->follow({1.0, 0.0, 0.0}, {NAN, 0.0, 0.0}, 1.0), hal::MoveStatus::kError);
  EXPECT_EQ(p->status() & hal::kStatusMoving, 0u);
}

// Tests that the status carries kStatusMoving while a move is under way and drops it on stop().
TEST(SimPlatform, StatusReportsMoving) {
  auto p = make(SimConfig{});
  p->sense(0.0);
  EXPECT_EQ(p->move_to({20.0, 0.0, 0.0}, 1.0), hal::MoveStatus::kMoving);
  EXPECT_NE(p->status() & hal::kStatusMoving, 0u);
  p->stop();
  EXPECT_EQ(p->status(), hal::kStatusOk);
}

// Tests that stop() brings the boat to rest (no current) even though a target was set.
TEST(SimPlatform, StopBringsBoatToRest) {
  auto p = make(SimConfig{});
  p->sense(0.0);
  for (int i = 1; i <= 100; ++i) {
    p->sense(i * 0.1);
    (void)p->move_to({100.0, 0.0, 0.0}, 1.0);
  }
  EXPECT_GT(p->true_state().surge_mps, 1.0);
  p->stop();
  p->sense(30.0);
  EXPECT_LT(p->true_state().surge_mps, 0.01);
}

// Tests that when move_to stops being called the vehicle fails safe to neutral after the command timeout.
TEST(SimPlatform, CommandTimeoutStops) {
  SimConfig c;
  c.command_timeout_s = 2.0;
  auto p = make(c);
  p->sense(0.0);
  (void)p->move_to({100.0, 0.0, 0.0}, 1.0);
  p->sense(1.9);
  EXPECT_NE(p->status() & hal::kStatusMoving, 0u);
  p->sense(30.0);
  EXPECT_EQ(p->status() & hal::kStatusMoving, 0u);
  EXPECT_LT(p->true_state().surge_mps, 0.01);
}

// Tests that the first sense() call sets virtual time zero, whatever the caller's clock reads.
TEST(SimPlatform, FirstSenseSetsTimeZero) {
  auto p = make(SimConfig{});
  p->sense(1000.0);
  EXPECT_EQ(p->sim_time_s(), 0.0);
  p->sense(1002.5);
  EXPECT_NEAR(p->sim_time_s(), 2.5, 1e-9);
  p->sense(1001.0);  // going back in time does nothing
  EXPECT_NEAR(p->sim_time_s(), 2.5, 1e-9);
}

}  // namespace
}  // namespace flotilla::sim

namespace flotilla::sim {
namespace {

// Tests that a boat comes about for a target close behind it whatever the sensor noise (a wound-up
// cross-track integral once made a quarter of these seeds orbit the target for ever).
TEST(SimPlatform, BoatComesAboutForTargetsBehindWithAnyNoise) {
  int missed = 0;
  for (int k = 0; k < 40; ++k) {
    SimConfig c;
    c.boat.min_turn_radius_m = 4.0;
    c.seed = static_cast<uint64_t>(1 + k);
    auto p = std::move(SimPlatform::create(c)).value();
    const hal::Position target(-10.0, (k - 20) * 0.01, 0.0);
    p->sense(0.0);
    bool arrived = false;
    for (int i = 0; i <= 1200 && !arrived; ++i) {
      p->sense(i / 10.0);
      arrived = p->move_to(target, 1.0) == hal::MoveStatus::kArrived;
    }
    missed += arrived ? 0 : 1;
  }
  EXPECT_EQ(missed, 0);
}

}  // namespace
}  // namespace flotilla::sim
