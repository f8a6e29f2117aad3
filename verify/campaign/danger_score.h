// How close a trial came to failing, as one number: the level the cross-entropy method climbs
// (verify/stats/cross_entropy.h) toward the failures that importance sampling then weighs.
#pragma once

#include "algorithms/mission_outcome.h"
#include "verify/campaign/trial_record.h"

namespace flotilla::verify {

/// A score that is >= 1 exactly when the trial failed, and grows as it nears failing: the larger of
/// - exposure: longest_exposure_s / exposure_s (a picture needs a run of exposure_s), or, when the
///   photographer never had a clear line of sight, 0.5 exp(max_los_clearance_m) (the margin by which it was
///   blocked; 0 when never in camera range);
/// - collision: collision_distance_m / min_separation_m, when collisions fail the mission (collisions_fail).
/// Error trials score -infinity (they never enter an elite). Only the cross-entropy stage uses it; the
/// estimate counts failures themselves, so a poor score costs trials, never correctness.
double danger_score(const TrialRecord& r, const algorithms::MissionOutcomeParams& params);

}  // namespace flotilla::verify
