#include "algorithms/photographer_algorithms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "algorithm_fixture.h"
#include "kb/record.h"
#include "recording_platform.h"
#include "sim_hal/sim_platform.h"

namespace flotilla::algorithms {
namespace {

using testing::BadArgsCase;
using testing::make;
using testing::put_location;
using testing::RecordingPlatform;

double bearing(const Eigen::Vector2d& p) {
  return std::atan2(p.y(), p.x());
}

class PhotographerBadArgs : public ::testing::TestWithParam<BadArgsCase> {};

// Tests that the photographer factory entries refuse a bad argument and name it.
TEST_P(PhotographerBadArgs, RefusesNamingTheArgument) {
  testing::expect_refused_naming_the_argument(GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PhotographerBadArgs,
    ::testing::Values(
        BadArgsCase{"stalk", {{"vip", "v"}, {"zoom", "2"}}, "zoom"}, BadArgsCase{"stalk", {}, "vip"},
        BadArgsCase{"stalk", {{"vip", "v"}, {"camera_range", "-10"}}, "camera_range"},
        BadArgsCase{"stalk", {{"vip", "v"}, {"speed", "0"}}, "speed"},
        BadArgsCase{"stalk", {{"vip", "v"}, {"direction", "left"}}, "direction"},
        BadArgsCase{"stalk", {{"vip", "v"}, {"tolerance", "big"}}, "tolerance"},
        BadArgsCase{"flank", {{"vip", "v"}}, "protectors"},
        BadArgsCase{"flank", {{"protectors", "a,b"}}, "vip"},
        BadArgsCase{"flank", {{"vip", "v"}, {"protectors", "a,v"}}, "protectors"},
        BadArgsCase{"flank", {{"vip", "v"}, {"protectors", "a"}, {"protect_radius", "-1"}}, "protect_radius"},
        BadArgsCase{"flank", {{"vip", "v"}, {"protectors", "a"}, {"direction", "cw"}}, "direction"}));

// Runs @p ticks ticks of 0.1 s of @p a on a platform that stays at @p at; returns the last target.
Eigen::Vector2d run_still(kb::KnowledgeBase& kb, Algorithm& a, const Eigen::Vector2d& at, int ticks) {
  RecordingPlatform platform({at.x(), at.y(), 0.0});
  for (int k = 0; k < ticks; ++k) {
    AlgorithmContext ctx{kb, platform, "cam", 0.1 * k};
    a.execute(ctx);
  }
  return platform.target().value_or(Eigen::Vector3d::Zero()).head<2>();
}

// Tests that the stalk carrot starts at the photographer's bearing and goes clockwise by default.
TEST(Stalk, CarrotGoesClockwiseOnTheCircle) {
  kb::KnowledgeBase kb(kb::writer_id_for("cam"));
  put_location(kb, "vip", {0.0, 0.0});
  auto a = make("stalk", {{"vip", "vip"}});
  const Eigen::Vector2d target = run_still(kb, *a, {30.0, 0.0}, 11);  // 10 steps of 0.1 s at 1 m/s
  EXPECT_NEAR(target.norm(), 10.0, 1e-9);
  EXPECT_NEAR(bearing(target), -0.1, 1e-9);
}

// Tests that direction=ccw makes the stalk carrot go counterclockwise.
TEST(Stalk, CarrotGoesCounterclockwiseOnRequest) {
  kb::KnowledgeBase kb(kb::writer_id_for("cam"));
  put_location(kb, "vip", {0.0, 0.0});
  auto a = make("stalk", {{"vip", "vip"}, {"direction", "ccw"}});
  const Eigen::Vector2d target = run_still(kb, *a, {30.0, 0.0}, 11);
  EXPECT_NEAR(bearing(target), 0.1, 1e-9);
}

// Tests that a simulated boat stalking a VIP keeps near camera range while going clockwise around it.
TEST(Stalk, SimulatedBoatCirclesAtCameraRange) {
  kb::KnowledgeBase kb(kb::writer_id_for("cam"));
  put_location(kb, "vip", {0.0, 0.0});
  sim::SimConfig config;
  config.start_m = {10.0, 0.0, 0.0};
  config.heading_rad = -std::numbers::pi / 2;  // already facing clockwise
  auto created = sim::SimPlatform::create(config);
  ASSERT_TRUE(created.ok()) << created.error();
  sim::SimPlatform& boat = *created.value();
  auto a = make("stalk", {{"vip", "vip"}});
  double swept_rad = 0.0;
  double previous = 0.0;
  double worst_error_m = 0.0;
  for (int k = 0; k <= 600; ++k) {  // 60 s at 10 Hz
    const double t = 0.1 * k;
    boat.sense(t);
    AlgorithmContext ctx{kb, boat, "cam", t};
    a->execute(ctx);
    const Eigen::Vector2d at = boat.true_pose_now().position.head<2>();
    if (k > 0) swept_rad += wrap_angle_rad(bearing(at) - previous);
    previous = bearing(at);
    if (t > 10.0) worst_error_m = std::max(worst_error_m, std::abs(at.norm() - 10.0));
  }
  EXPECT_LT(worst_error_m, 1.5);
  // 60 s at 1 m/s on a 10 m circle is 6 rad clockwise; allow for the start-up and guidance lag.
  EXPECT_LT(swept_rad, -4.0);
  EXPECT_GT(swept_rad, -7.0);
}

// Protectors ringing the VIP at 3 m everywhere except around @p gap_rad.
void put_ring_with_gap(kb::KnowledgeBase& kb, double gap_rad, std::string& ids) {
  int n = 0;
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * std::numbers::pi * k / 12;
    if (std::abs(wrap_angle_rad(a - gap_rad)) < 1.0) continue;
    const std::string id = "p" + std::to_string(n++);
    put_location(kb, id, 3.0 * Eigen::Vector2d(std::cos(a), std::sin(a)));
    ids += (ids.empty() ? "" : ",") + id;
  }
}

// Tests that flank picks the uncovered side and heads there the shorter way round (clockwise here).
TEST(Flank, HeadsForTheGapClockwise) {
  kb::KnowledgeBase kb(kb::writer_id_for("cam"));
  put_location(kb, "vip", {0.0, 0.0});
  std::string ids;
  put_ring_with_gap(kb, -std::numbers::pi / 2, ids);  // gap to the south
  auto a = make("flank", {{"vip", "vip"}, {"protectors", ids}});
  const Eigen::Vector2d target = run_still(kb, *a, {10.0, 0.0}, 5);  // photographer east of the VIP
  const auto& flank = static_cast<const FlankAlgorithm&>(*a);
  EXPECT_LT(std::abs(wrap_angle_rad(flank.goal_bearing_rad() + std::numbers::pi / 2)), 0.6);
  EXPECT_LT(bearing(target), 0.0);  // carrot moved clockwise, toward the south
  EXPECT_NEAR(target.norm(), 10.0, 1e-9);
}

// Tests that with the gap to the north flank goes counterclockwise instead.
TEST(Flank, HeadsForTheGapCounterclockwise) {
  kb::KnowledgeBase kb(kb::writer_id_for("cam"));
  put_location(kb, "vip", {0.0, 0.0});
  std::string ids;
  put_ring_with_gap(kb, std::numbers::pi / 2, ids);
  auto a = make("flank", {{"vip", "vip"}, {"protectors", ids}});
  const Eigen::Vector2d target = run_still(kb, *a, {10.0, 0.0}, 5);
  const auto& flank = static_cast<const FlankAlgorithm&>(*a);
  EXPECT_LT(std::abs(wrap_angle_rad(flank.goal_bearing_rad() - std::numbers::pi / 2)), 0.6);
  EXPECT_GT(bearing(target), 0.0);
}

// Tests that flank stays on its bearing when nothing covers it.
TEST(Flank, StaysWhenAlreadyClear) {
  kb::KnowledgeBase kb(kb::writer_id_for("cam"));
  put_location(kb, "vip", {0.0, 0.0});
  put_location(kb, "p0", {-3.0, 0.0});  // behind the VIP
  auto a = make("flank", {{"vip", "vip"}, {"protectors", "p0"}});
  const Eigen::Vector2d target = run_still(kb, *a, {10.0, 0.0}, 5);
  EXPECT_NEAR(bearing(target), 0.0, 1e-9);
}

}  // namespace
}  // namespace flotilla::algorithms
