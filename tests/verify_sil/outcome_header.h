// The outcome.csv header as docs/VERIFY.md documents it, spelled out here (not taken from
// verify/sil/outcome_file.h) so that the suites check the file against the documentation.
#pragma once

namespace flotilla::verify::testing {

inline constexpr const char* kDocumentedOutcomeHeader =
    "outcome,failure_kind,first_failure_s,vehicles,first_exposure_failure_s,first_collision_s,"
    "collided_pairs,longest_exposure_s,min_separation_m,protect_radius_m,camera_range_m,"
    "collision_distance_m,exposure_s";

}  // namespace flotilla::verify::testing
