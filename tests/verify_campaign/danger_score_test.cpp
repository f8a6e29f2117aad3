// The cross-entropy stage's danger score (verify/campaign/danger_score.h) on hand-made trial rows.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "verify/campaign/danger_score.h"

namespace flotilla::verify {
namespace {

TrialRecord row(TrialOutcome outcome, double longest_exposure_s, double clearance_m, double separation_m) {
  TrialRecord r;
  r.outcome = outcome;
  r.longest_exposure_s = longest_exposure_s;
  r.max_los_clearance_m = clearance_m;
  r.min_separation_m = separation_m;
  return r;
}

// Tests that a failure scores at least 1, a success below 1, graded by exposure and by separation.
TEST(DangerScore, FailuresReachOneAndSuccessesAreGraded) {
  algorithms::MissionOutcomeParams p;
  p.exposure_s = 2;
  p.collision_distance_m = 0.5;
  EXPECT_GE(danger_score(row(TrialOutcome::kFailure, 2.5, 1.0, 3.0), p), 1.0);
  EXPECT_DOUBLE_EQ(danger_score(row(TrialOutcome::kSuccess, 1.0, 0.5, 3.0), p), 0.5);
  EXPECT_NEAR(danger_score(row(TrialOutcome::kSuccess, 0, -1.0, 3.0), p), 0.5 * std::exp(-1.0), 1e-12);
  EXPECT_NEAR(danger_score(row(TrialOutcome::kSuccess, 0, -3.0, 1.0), p), 0.5, 1e-12);  // 0.5 m / 1 m
  EXPECT_LT(danger_score(row(TrialOutcome::kSuccess, 0, -3.0, 0.2), p), 1.0);
  EXPECT_EQ(danger_score(row(TrialOutcome::kError, 2.5, 1.0, 3.0), p),
            -std::numeric_limits<double>::infinity());
}

// Tests that unscored collisions (outcome.score_collisions = false, as in the paper's Table I) do not raise
// the score: a trial whose vehicles touched but whose photographer never saw the VIP is not near failing.
// Before, such trials scored just under 1 and the cross-entropy stage climbed toward collisions.
TEST(DangerScore, UnscoredCollisionsDoNotCount) {
  algorithms::MissionOutcomeParams p;
  p.exposure_s = 2;
  p.collision_distance_m = 0.5;
  p.collisions_fail = false;
  EXPECT_NEAR(danger_score(row(TrialOutcome::kSuccess, 0, -3.0, 0.1), p), 0.5 * std::exp(-3.0), 1e-12);
  EXPECT_DOUBLE_EQ(danger_score(row(TrialOutcome::kSuccess, 0.5, 1.0, 0.1), p), 0.25);
}

}  // namespace
}  // namespace flotilla::verify
