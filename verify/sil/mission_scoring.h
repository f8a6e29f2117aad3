// Scores a Paparazzi mission from the vehicles' true states (never the noisy estimates).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/mission_outcome.h"
#include "verify/sil/fleet_monitor.h"

namespace flotilla::verify {

/// `track` in time order with one sample per time (the first received of equal times kept).
std::vector<TruthSample> time_ordered(std::vector<TruthSample> track);

/// The ids in the order score_mission() hands vehicles to the MissionOutcomeAccumulator: photographer, VIP,
/// protectors, others (each group by id). Empty when there is no vip or photographer.
std::vector<std::string> scoring_order(const std::map<std::string, std::string>& roles);

/// "a+b" for each pair in outcome.collided_pairs (ids in scoring_order(roles)), space-separated.
std::string collided_pair_names(const std::map<std::string, std::string>& roles,
                                const algorithms::MissionOutcome& outcome);

/// Evaluates the outcome predicate at each photographer sample time in [0, duration_s], with the other
/// vehicles' truths interpolated linearly in time. `roles` maps agent id -> vip|photographer|protector|other.
/// Returns nullopt when there is no vip or photographer, or too few samples to score.
std::optional<algorithms::MissionOutcome> score_mission(
    const std::map<std::string, std::string>& roles,
    const std::map<std::string, std::vector<TruthSample>>& truth,
    const algorithms::MissionOutcomeParams& params, double duration_s);

}  // namespace flotilla::verify
