// Line-of-sight guidance for non-holonomic boats: a lookahead point on the leg from where the move started to
// the target, an integral cross-track term against steady currents, a heading PID for yaw rate, and a speed
// schedule that slows near the target and while the heading error is large. follow() is the law for a moving
// target (a formation slot): steer and pace by the target's velocity plus a pull toward it, so that the boat
// rides along with the target instead of ramping down to it, stopping and starting again.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "hal/guidance.h"
#include "hal/pid.h"

namespace flotilla::hal {

/// Tuning of SurfaceGuidance; the defaults suit a Platypus Lutra (about 1 m long, 2 m/s top speed).
struct SurfaceGuidanceParams {
  double cruise_speed_mps = 1.5;     ///< surge command far from the target, heading aligned
  double min_speed_mps = 0.4;        ///< surge kept while turning or approaching, so the hull can still turn
  double slowdown_radius_m = 6.0;    ///< the surge command ramps down linearly inside this distance
  double lookahead_m = 4.0;          ///< LOS lookahead distance along the leg
  double crosstrack_ki_per_s = 0.1;  ///< integral gain on cross-track error (0 disables; counters currents)
  double min_turn_radius_m = 1.0;    ///< tightest turn of the hull; 0 if it can turn in place
  double new_leg_threshold_m = 0.5;  ///< a target moved by more than this starts a new leg from the boat
  double still_target_mps = 0.05;    ///< follow(): a target slower than this is still (update() is used)
  PidGains heading{/*kp=*/1.5, /*ki=*/0.0, /*kd=*/0.1, /*output_limit=*/1.0, /*integral_limit=*/0.3};
};

/// LOS guidance producing SurgeYawCommand. Distances are horizontal (z is ignored).
class SurfaceGuidance final : public Guidance {
 public:
  explicit SurfaceGuidance(const SurfaceGuidanceParams& params = {});

  MotionKind kind() const override { return MotionKind::kSurface; }
  [[nodiscard]] GuidanceOutput update(const Pose& estimate, const Position& target, double tolerance_m,
                                      double dt_s) override;
  MotionCommand stop_command() const override { return SurgeYawCommand{}; }
  /// The moving-target law: the desired ground velocity is the target's velocity plus
  /// (cruise_speed / slowdown_radius) times the offset to the target beyond the tolerance (none within it),
  /// capped at cruise speed; the boat steers
  /// along it and surges at its size times the cosine of the heading error. Below min_speed (steerage way)
  /// only while nearly aligned: to turn, it keeps min_speed. Within tolerance it reports arrival but keeps
  /// riding along with the target. A target slower than still_target_mps is handed to update().
  [[nodiscard]] GuidanceOutput follow(const Pose& estimate, const Position& target,
                                      const Eigen::Vector3d& target_velocity_mps, double tolerance_m,
                                      double dt_s) override;
  void reset() override;

  /// Signed cross-track error of the last update in metres, positive when the boat is left of the leg.
  double cross_track_m() const { return cross_track_m_; }
  /// Heading the last update steered to, radians CCW from east.
  double desired_heading_rad() const { return desired_heading_rad_; }
  /// The parameters in use.
  const SurfaceGuidanceParams& params() const { return params_; }

 private:
  SurfaceGuidanceParams params_;
  Pid heading_pid_;
  std::optional<Eigen::Vector2d> leg_start_;
  Eigen::Vector2d leg_target_ = Eigen::Vector2d::Zero();
  double crosstrack_integral_ms_ = 0.0;
  double cross_track_m_ = 0.0;
  // Committed turn direction while coming about (+1 left, -1 right, 0 none), with hysteresis.
  int turn_side_ = 0;
  static constexpr double kCommitTurnRad = 2.0;   // about 115 degrees off
  static constexpr double kReleaseTurnRad = 1.2;  // about 70 degrees off
  static constexpr double kTrackingRad = 0.8;     // cross-track integral only within ~45 degrees of the leg
  static constexpr double kSlowAlignRad = 0.35;   // follow(): under min_speed only within ~20 degrees
  // Heading error after the turn-direction commitment (hysteresis near +-pi), shared by both laws.
  double committed_error(double heading_error);
  double desired_heading_rad_ = 0.0;
};

}  // namespace flotilla::hal
