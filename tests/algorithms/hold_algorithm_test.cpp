#include <gtest/gtest.h>

#include <memory>

#include "algorithm_fixture.h"
#include "algorithms/basic_algorithms.h"
#include "recording_platform.h"

namespace flotilla::algorithms {
namespace {

using testing::BadArgsCase;
using testing::make;
using testing::put_location;
using testing::RecordingPlatform;

class HoldBadArgs : public ::testing::TestWithParam<BadArgsCase> {};

// Tests that hold refuses a bad argument and names it.
TEST_P(HoldBadArgs, RefusesNamingTheArgument) {
  testing::expect_refused_naming_the_argument(GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HoldBadArgs,
    ::testing::Values(BadArgsCase{"hold", {{"tolerance", "0"}}, "tolerance"},
                      BadArgsCase{"hold", {{"avoid", "a,,b"}}, "avoid"},
                      BadArgsCase{"hold", {{"clearance", "2"}}, "clearance"},
                      BadArgsCase{"hold", {{"turn_radius", "1"}}, "turn_radius"},
                      BadArgsCase{"hold", {{"avoid", "p"}, {"clearance", "0"}}, "clearance"},
                      BadArgsCase{"hold", {{"avoid", "p"}, {"turn_radius", "-1"}}, "turn_radius"}));

// The target hold gives a vehicle at (1, 0) (facing east, at rest) while agent p, if placed, sits at
// (-1, 0).
Eigen::Vector2d hold_target(const AlgorithmArgs& args, bool place_p) {
  kb::KnowledgeBase kb(kb::writer_id_for("vip"));
  if (place_p) put_location(kb, "p", {-1.0, 0.0});
  auto a = make("hold", args);
  RecordingPlatform platform({1.0, 0.0, 0.0});
  AlgorithmContext ctx{kb, platform, "vip", 0.0};
  a->execute(ctx);
  return platform.target().value_or(Eigen::Vector3d::Constant(99.0)).head<2>();
}

// Tests that a holding vehicle told to give way to p does not go back to a position p has taken, waits
// where it is while p stands in its way, and that without avoid (the default) it goes straight back.
TEST(Hold, GivesWayToTheAgentsItAvoids) {
  const AlgorithmArgs at_origin = {{"position", "0,0"}, {"tolerance", "0.2"}};
  EXPECT_LT(hold_target(at_origin, true).norm(), 1e-12);  // not avoiding: straight back

  AlgorithmArgs avoiding = at_origin;
  avoiding["avoid"] = "p";
  EXPECT_LT(hold_target(avoiding, false).norm(), 1e-12);  // p unknown: nothing to avoid
  const Eigen::Vector2d target = hold_target(avoiding, true);
  EXPECT_GE((target - Eigen::Vector2d(-1.0, 0.0)).norm(), 1.5 - 1e-9) << target.transpose();

  AlgorithmArgs beyond_p = avoiding;  // the way back runs through p: wait, do not dodge round it
  beyond_p["position"] = "-3,0";
  EXPECT_LT((hold_target(beyond_p, true) - Eigen::Vector2d(1.0, 0.0)).norm(), 1e-12);
  beyond_p.erase("avoid");
  EXPECT_LT((hold_target(beyond_p, true) - Eigen::Vector2d(-3.0, 0.0)).norm(), 1e-12);
}

}  // namespace
}  // namespace flotilla::algorithms
