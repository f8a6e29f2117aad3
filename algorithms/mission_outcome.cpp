#include "algorithms/mission_outcome.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "algorithms/line_of_sight.h"

namespace flotilla::algorithms {
namespace {

constexpr double kMaxCameraRangeM = 1e6;
constexpr double kMaxExposureS = 3600.0;
constexpr double kMaxVehicleDistanceM = 1000.0;

GeometryStatus check_range(const char* name, double value, double low, double high, bool low_open) {
  const bool ok = (low_open ? value > low : value >= low) && value <= high;
  if (ok) return GeometryStatus();
  return GeometryStatus::error(std::string("mission outcome ") + name + " " + format_geometry_number(value) +
                               " must be in " + (low_open ? "(" : "[") + format_geometry_number(low) + ", " +
                               format_geometry_number(high) + "]");
}

bool all_finite(std::span<const Eigen::Vector2d> points) {
  return std::all_of(points.begin(), points.end(), [](const Eigen::Vector2d& p) { return p.allFinite(); });
}

void take_earliest(std::optional<double>& slot, double t_s) {
  if (!slot || t_s < *slot) slot = t_s;
}

}  // namespace

MissionOutcomeAccumulator::MissionOutcomeAccumulator(const MissionOutcomeParams& params) : params_(params) {
  outcome_.min_separation_m = std::numeric_limits<double>::infinity();
  outcome_.max_los_clearance_m = -std::numeric_limits<double>::infinity();
}

const char* failure_kind(const MissionOutcome& outcome) {
  if (!outcome.failed || !outcome.first_failure_s) return "";
  const double t = *outcome.first_failure_s;
  const bool picture = outcome.first_exposure_failure_s == t;
  const bool collision = outcome.collision_failed && outcome.first_collision_s == t;
  if (picture && collision) return "picture+collision";
  return collision ? "collision" : "picture";
}

GeometryResult<MissionOutcomeAccumulator> MissionOutcomeAccumulator::create(
    const MissionOutcomeParams& params) {
  using Result = GeometryResult<MissionOutcomeAccumulator>;
  for (const GeometryStatus& status :
       {check_range("camera_range_m", params.camera_range_m, 0.0, kMaxCameraRangeM, /* low_open = */ true),
        check_range("exposure_s", params.exposure_s, 0.0, kMaxExposureS, false),
        check_range("protector_radius_m", params.protector_radius_m, 0.0, kMaxVehicleDistanceM, false),
        check_range("collision_distance_m", params.collision_distance_m, 0.0, kMaxVehicleDistanceM, false)}) {
    if (!status.ok()) return Result::failure(status.message());
  }
  return MissionOutcomeAccumulator(params);
}

void MissionOutcomeAccumulator::record_exposure_failure(double t_s) {
  run_failed_ = true;
  ++outcome_.exposure_failures;
  take_earliest(outcome_.first_exposure_failure_s, t_s);
  take_earliest(outcome_.first_failure_s, t_s);
  outcome_.failed = true;
}

void MissionOutcomeAccumulator::record_collisions(double t_s, const std::vector<Eigen::Vector2d>& vehicles) {
  const std::size_t n = vehicles.size();
  if (n != last_vehicle_count_) {
    colliding_.assign(n * (n - std::min<std::size_t>(n, 1)) / 2, false);
    last_vehicle_count_ = n;
  }
  std::size_t pair = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j, ++pair) {
      const double d_m = (vehicles[i] - vehicles[j]).norm();
      outcome_.min_separation_m = std::min(outcome_.min_separation_m, d_m);
      const bool colliding = d_m < params_.collision_distance_m;
      if (colliding && !colliding_[pair]) {
        ++outcome_.collision_count;
        take_earliest(outcome_.first_collision_s, t_s);
        const std::pair<std::size_t, std::size_t> ij(i, j);
        if (std::find(outcome_.collided_pairs.begin(), outcome_.collided_pairs.end(), ij) ==
            outcome_.collided_pairs.end())
          outcome_.collided_pairs.push_back(ij);
        if (params_.collisions_fail) {
          take_earliest(outcome_.first_failure_s, t_s);
          outcome_.failed = true;
          outcome_.collision_failed = true;
        }
      }
      colliding_[pair] = colliding;
    }
  }
}

GeometryStatus MissionOutcomeAccumulator::add_tick(double t_s, const Eigen::Vector2d& photographer_m,
                                                   const Eigen::Vector2d& vip_m,
                                                   std::span<const Eigen::Vector2d> protectors_m,
                                                   std::span<const Eigen::Vector2d> others_m) {
  if (!std::isfinite(t_s) || !photographer_m.allFinite() || !vip_m.allFinite() || !all_finite(protectors_m) ||
      !all_finite(others_m)) {
    return GeometryStatus::error("mission outcome tick at t " + format_geometry_number(t_s) +
                                 " s has a non-finite time or position");
  }
  if (last_t_s_ && !(t_s > *last_t_s_)) {
    return GeometryStatus::error("mission outcome tick at t " + format_geometry_number(t_s) +
                                 " s is not after the previous tick at " +
                                 format_geometry_number(*last_t_s_) + " s");
  }
  // Close the interval [last tick, t_s) with the state of the last tick.
  if (last_t_s_) {
    const double dt_s = t_s - *last_t_s_;
    outcome_.total_time_s += dt_s;
    if (last_in_range_) outcome_.in_range_time_s += dt_s;
    if (last_exposed_) {
      outcome_.exposed_time_s += dt_s;
      const double run_s = t_s - run_start_s_;
      outcome_.longest_exposure_s = std::max(outcome_.longest_exposure_s, run_s);
      if (!run_failed_ && run_s >= params_.exposure_s - kExposureSlackS) {
        record_exposure_failure(run_start_s_ + params_.exposure_s);
      }
    }
  }
  // Classify the new tick.
  const bool in_range = (photographer_m - vip_m).norm() <= params_.camera_range_m;
  const bool exposed =
      in_range && !line_of_sight_blocked(photographer_m, vip_m, protectors_m, params_.protector_radius_m);
  if (in_range) {
    outcome_.max_los_clearance_m =
        std::max(outcome_.max_los_clearance_m,
                 line_of_sight_clearance_m(photographer_m, vip_m, protectors_m, params_.protector_radius_m));
  }
  if (exposed && !last_exposed_) {
    run_start_s_ = t_s;
    run_failed_ = false;
    if (params_.exposure_s <= kExposureSlackS) record_exposure_failure(t_s);
  }
  vehicles_.clear();
  vehicles_.push_back(photographer_m);
  vehicles_.push_back(vip_m);
  vehicles_.insert(vehicles_.end(), protectors_m.begin(), protectors_m.end());
  vehicles_.insert(vehicles_.end(), others_m.begin(), others_m.end());
  record_collisions(t_s, vehicles_);

  last_t_s_ = t_s;
  last_exposed_ = exposed;
  last_in_range_ = in_range;
  ++outcome_.ticks;
  outcome_.covered_fraction =
      outcome_.total_time_s > 0.0 ? 1.0 - outcome_.exposed_time_s / outcome_.total_time_s : 1.0;
  return GeometryStatus();
}

}  // namespace flotilla::algorithms
