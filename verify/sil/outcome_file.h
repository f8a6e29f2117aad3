// DIR/outcome.csv beside a recording's poses.csv: how the mission was scored, so that `flotilla plot` can
// mark the failure (what, when, between whom) and the predicate's radii on the trajectories.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "algorithms/mission_outcome.h"
#include "kb/status.h"

namespace flotilla::verify {

/// The header of outcome.csv (one row follows; times in virtual seconds, distances in metres, empty when
/// none): outcome (success|failure), failure_kind (picture|collision|picture+collision), first_failure_s,
/// vehicles (the ids that failed it, "a+b": photographer+VIP for a picture, the first pair to come within
/// collision distance otherwise), first_exposure_failure_s, first_collision_s, collided_pairs (space-
/// separated "a+b" in order of first contact), longest_exposure_s, min_separation_m, then the predicate's
/// parameters protect_radius_m, camera_range_m, collision_distance_m, exposure_s.
inline constexpr const char* kOutcomeCsvHeader =
    "outcome,failure_kind,first_failure_s,vehicles,first_exposure_failure_s,first_collision_s,collided_pairs,"
    "longest_exposure_s,min_separation_m,protect_radius_m,camera_range_m,collision_distance_m,exposure_s";

/// Writes DIR/outcome.csv for `outcome` (`roles`: agent id -> role, as score_mission() took them). With no
/// outcome (a mission cut short, or one without vip and photographer) removes a stale DIR/outcome.csv
/// instead. Fails if the file cannot be written.
[[nodiscard]] Status write_outcome_csv(const std::string& dir,
                                       const std::map<std::string, std::string>& roles,
                                       const algorithms::MissionOutcomeParams& params,
                                       const std::optional<algorithms::MissionOutcome>& outcome);

}  // namespace flotilla::verify
