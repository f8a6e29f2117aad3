#pragma once
/// @file
/// Scores a Paparazzi run from the true per-tick states: did the photographer get its picture (an
/// unblocked line of sight to the VIP, within camera range, for exposure_s continuous seconds), did any two
/// vehicles collide, and how well was the VIP covered. Used by simulation verification and video analysis.
///
/// Time model (sample and hold): the state given at tick k holds from t_k until the next tick t_{k+1}; the
/// last tick adds no duration. A tick is EXPOSED when the photographer is within camera_range_m of the VIP
/// and no protector disk (radius protector_radius_m) blocks the segment between them; otherwise it is
/// COVERED (blocked, or the photographer out of range).

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/geometry_result.h"

namespace flotilla::algorithms {

/// Default camera range, metres: beyond it the photographer cannot take a usable picture.
inline constexpr double kDefaultCameraRangeM = 30.0;
/// Default continuous exposure needed for a picture, seconds.
inline constexpr double kDefaultExposureS = 2.0;
/// Default blocking radius of a protector, metres (about the half-length of a small boat).
inline constexpr double kDefaultProtectorRadiusM = 1.0;
/// Default distance under which two vehicles have collided, metres.
inline constexpr double kDefaultCollisionDistanceM = 1.0;
/// Exposure runs within this many seconds of exposure_s count as reaching it (absorbs tick rounding).
inline constexpr double kExposureSlackS = 1e-9;

/// Thresholds of the mission outcome.
struct MissionOutcomeParams {
  double camera_range_m = kDefaultCameraRangeM;              ///< (0, 1e6] m
  double exposure_s = kDefaultExposureS;                     ///< [0, 3600] s; 0: any exposed tick fails
  double protector_radius_m = kDefaultProtectorRadiusM;      ///< [0, 1000] m
  double collision_distance_m = kDefaultCollisionDistanceM;  ///< [0, 1000] m; 0 disables collisions
  /// Whether a collision fails the mission. When false collisions are still counted (collision_count,
  /// first_collision_s, min_separation_m) but only the picture decides (the paper scores line of sight only).
  bool collisions_fail = true;
};

/// The figures accumulated so far.
struct MissionOutcome {
  bool failed = false;                    ///< a picture was taken, or a collision happened (if scored)
  std::optional<double> first_failure_s;  ///< earliest of the two times below (collisions only if scored)
  std::optional<double> first_exposure_failure_s;  ///< when the first exposure run reached exposure_s
  std::optional<double> first_collision_s;         ///< first tick with two vehicles too close
  bool collision_failed = false;                   ///< a collision failed the mission (collisions scored)
  std::size_t ticks = 0;                           ///< ticks accepted
  double total_time_s = 0.0;                       ///< last tick time minus first tick time
  double exposed_time_s = 0.0;                     ///< time spent exposed
  double in_range_time_s = 0.0;                    ///< time with the photographer within camera range
  double covered_fraction = 1.0;                   ///< 1 - exposed/total (1 when total_time_s is 0)
  double longest_exposure_s = 0.0;                 ///< longest continuous exposed run
  std::size_t exposure_failures = 0;               ///< exposure runs that reached exposure_s
  std::size_t collision_count = 0;                 ///< pairs that came within collision distance (per entry)
  /// Each pair that collided at least once, as indices in add_tick()'s vehicle order (photographer, VIP,
  /// protectors, others), in order of first contact.
  std::vector<std::pair<std::size_t, std::size_t>> collided_pairs;
  double min_separation_m = 0.0;  ///< closest approach of any two vehicles (+inf if < 2)
  /// Largest line-of-sight clearance over in-range ticks (line_of_sight_clearance_m(): > 0 means exposed
  /// with that margin); -infinity if never in range, +infinity if in range with no protectors.
  double max_los_clearance_m = 0.0;
};

/// What failed first, at first_failure_s: "picture", "collision" or "picture+collision" (the same tick);
/// "" when the mission did not fail.
const char* failure_kind(const MissionOutcome& outcome);

/// Accumulates ticks and computes the MissionOutcome incrementally (O(vehicles^2) per tick).
class MissionOutcomeAccumulator {
 public:
  /// Builds an accumulator; fails if a parameter is outside its documented range.
  static GeometryResult<MissionOutcomeAccumulator> create(const MissionOutcomeParams& params = {});

  /// Adds the true state at time t_s. Vehicles for collisions: photographer, VIP, protectors, others (in
  /// that order; keep the order stable between ticks). Others take part in collisions but do not block the
  /// line of sight. Fails (and changes nothing) on a non-finite value or t_s not after the previous tick.
  GeometryStatus add_tick(double t_s, const Eigen::Vector2d& photographer_m, const Eigen::Vector2d& vip_m,
                          std::span<const Eigen::Vector2d> protectors_m,
                          std::span<const Eigen::Vector2d> others_m = {});

  /// The outcome over the ticks so far.
  const MissionOutcome& outcome() const { return outcome_; }

 private:
  explicit MissionOutcomeAccumulator(const MissionOutcomeParams& params);
  void record_exposure_failure(double t_s);
  void record_collisions(double t_s, const std::vector<Eigen::Vector2d>& vehicles);

  MissionOutcomeParams params_;
  MissionOutcome outcome_;
  std::optional<double> last_t_s_;
  bool last_exposed_ = false;
  bool last_in_range_ = false;
  double run_start_s_ = 0.0;     // start of the current exposed run (valid while last_exposed_)
  bool run_failed_ = false;      // the current run already reached exposure_s
  std::vector<bool> colliding_;  // per vehicle pair at the previous tick
  std::size_t last_vehicle_count_ = 0;
  std::vector<Eigen::Vector2d> vehicles_;  // scratch
};

}  // namespace flotilla::algorithms
