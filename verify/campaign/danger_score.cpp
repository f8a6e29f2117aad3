#include "verify/campaign/danger_score.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flotilla::verify {

double danger_score(const TrialRecord& r, const algorithms::MissionOutcomeParams& p) {
  if (r.outcome == TrialOutcome::kError) return -std::numeric_limits<double>::infinity();
  double exposure = 0;
  if (r.longest_exposure_s > 0) {
    exposure = p.exposure_s > 0 ? r.longest_exposure_s / p.exposure_s : 1.0;
  } else if (std::isfinite(r.max_los_clearance_m)) {
    exposure = 0.5 * std::exp(std::min(r.max_los_clearance_m, 0.0));
  }
  // Only what the outcome scores: with collisions unscored (outcome.score_collisions = false) a near-miss
  // is no nearer to failing, and grading it would steer the cross-entropy stage toward collisions.
  double collision = 0;
  if (p.collisions_fail && p.collision_distance_m > 0 && r.min_separation_m > 0 &&
      std::isfinite(r.min_separation_m))
    collision = p.collision_distance_m / r.min_separation_m;
  const double score = std::max(exposure, collision);
  // The outcome is the truth; the figures only grade how near a success came.
  return r.outcome == TrialOutcome::kFailure ? std::max(score, 1.0)
                                             : std::min(score, std::nextafter(1.0, 0.0));
}

}  // namespace flotilla::verify
