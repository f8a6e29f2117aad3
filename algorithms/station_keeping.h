#pragma once
/// @file
/// Holding a point with a boat. A boat cannot reverse, so every correction starts forward: guidance that
/// comes about each time a noisy GPS fix leaves its arrival tolerance walks the boat away from the point it
/// holds, a few centimetres per correction (a protector holding its start 3.7 m from the VIP crept into it
/// in 40 s; docs/PAPER.md, "Holding station"). StationKeeping averages the fixes (first-order, smoothing_s)
/// and asks for a return only once the average has left the point by more than drift_m, and then until it
/// is back within tolerance_m.

#include <Eigen/Core>

#include <optional>

namespace flotilla::algorithms {

/// Time constant of the fix average, seconds: GPS white noise (0.3 m per axis) averages down to about 0.1 m.
inline constexpr double kStationKeepingSmoothingS = 3.0;

class StationKeeping {
 public:
  /// Returns when the averaged fix is more than @p drift_m from the point, until it is within
  /// @p tolerance_m of it (drift_m <= tolerance_m: whenever it is outside the tolerance).
  StationKeeping(double drift_m, double tolerance_m, double smoothing_s = kStationKeepingSmoothingS)
      : drift_m_(drift_m), tolerance_m_(tolerance_m), smoothing_s_(smoothing_s) {}

  /// True if a vehicle whose fix at time @p now_s is @p own_m should move back to @p point_m; false: it
  /// should stay stopped where it is.
  bool should_return(double now_s, const Eigen::Vector2d& own_m, const Eigen::Vector2d& point_m);

  /// Forgets the average and any return under way (call when the vehicle stops holding).
  void reset() {
    average_m_.reset();
    returning_ = false;
  }

 private:
  double drift_m_;
  double tolerance_m_;
  double smoothing_s_;
  std::optional<Eigen::Vector2d> average_m_;
  double last_s_ = 0.0;
  bool returning_ = false;
};

}  // namespace flotilla::algorithms
