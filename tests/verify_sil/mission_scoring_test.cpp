#include "verify/sil/mission_scoring.h"

#include <gtest/gtest.h>

namespace flotilla::verify {
namespace {

// Tests that a protector sitting on the line of sight for the whole mission gives full coverage, and one that
// leaves halfway gives a failure after exposure_s, with tracks sampled at different times (interpolation).
TEST(MissionScoring, ScoresTrueTracks) {
  std::map<std::string, std::string> roles = {{"v", "vip"}, {"p", "photographer"}, {"g", "protector"}};
  std::map<std::string, std::vector<TruthSample>> truth;
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.2;
    truth["p"].push_back({t, 10, 0, 0});
    truth["v"].push_back({t + 0.05, 0, 0, 0});
    const double gy = t < 10 ? 0.0 : 8.0;  // leaves the line at t = 10
    truth["g"].push_back({t + 0.1, 5, gy, 0});
  }
  algorithms::MissionOutcomeParams params;
  params.camera_range_m = 30;
  params.exposure_s = 2;
  params.protector_radius_m = 1.5;
  auto outcome = score_mission(roles, truth, params, 20.0);
  ASSERT_TRUE(outcome.has_value());
  EXPECT_TRUE(outcome->failed);
  ASSERT_TRUE(outcome->first_failure_s.has_value());
  EXPECT_NEAR(*outcome->first_failure_s, 12.0, 0.3);
  EXPECT_NEAR(outcome->covered_fraction, 0.5, 0.03);
}

// Tests that the pairs that touched are named by id: a protector that passes through the VIP.
TEST(MissionScoring, NamesThePairsThatCollided) {
  std::map<std::string, std::string> roles = {
      {"v", "vip"}, {"cam", "photographer"}, {"g1", "protector"}, {"g2", "protector"}};
  std::map<std::string, std::vector<TruthSample>> truth;
  for (int i = 0; i <= 50; ++i) {
    const double t = i * 0.2;
    truth["cam"].push_back({t, 20, 0, 0});
    truth["v"].push_back({t, 0, 0, 0});
    truth["g1"].push_back({t, -5 + t, 0.2, 0});  // crosses the VIP at t = 5
    truth["g2"].push_back({t, 10, 5, 0});
  }
  algorithms::MissionOutcomeParams params;
  params.collision_distance_m = 0.5;
  auto outcome = score_mission(roles, truth, params, 10.0);
  ASSERT_TRUE(outcome.has_value());
  EXPECT_EQ(collided_pair_names(roles, *outcome), "v+g1");
  EXPECT_EQ(scoring_order(roles), (std::vector<std::string>{"cam", "v", "g1", "g2"}));
}

// Tests that missions without a vip and a photographer are not scored.
TEST(MissionScoring, NeedsVipAndPhotographer) {
  std::map<std::string, std::vector<TruthSample>> truth = {{"a", {{0, 0, 0, 0}, {1, 1, 0, 0}}}};
  EXPECT_FALSE(score_mission({{"a", "other"}}, truth, {}, 10).has_value());
}

}  // namespace
}  // namespace flotilla::verify
