#include "hal/surface_guidance.h"

#include <algorithm>
#include <cmath>

#include "hal/angles.h"

namespace flotilla::hal {

SurfaceGuidance::SurfaceGuidance(const SurfaceGuidanceParams& params)
    : params_(params), heading_pid_(params.heading) {}

void SurfaceGuidance::reset() {
  heading_pid_.reset();
  leg_start_.reset();
  crosstrack_integral_ms_ = 0.0;
  cross_track_m_ = 0.0;
  turn_side_ = 0;
}

double SurfaceGuidance::committed_error(double heading_error) {
  // Turning around (target far behind): commit to one turn direction. Near +-pi the sign of the error flips
  // with heading noise, and a boat that alternates left and right turns never comes about.
  if (std::abs(heading_error) > kCommitTurnRad) {
    if (turn_side_ == 0) turn_side_ = heading_error >= 0.0 ? 1 : -1;
    return turn_side_ * std::abs(heading_error);
  }
  if (std::abs(heading_error) < kReleaseTurnRad) turn_side_ = 0;
  return heading_error;
}

GuidanceOutput SurfaceGuidance::follow(const Pose& estimate, const Position& target,
                                       const Eigen::Vector3d& target_velocity_mps, double tolerance_m,
                                       double dt_s) {
  const Eigen::Vector2d target_v = target_velocity_mps.head<2>();
  if (!target_v.allFinite() || target_v.norm() < params_.still_target_mps) {
    return update(estimate, target, tolerance_m, dt_s);
  }
  const double tol = (tolerance_m > 0.0 && std::isfinite(tolerance_m)) ? tolerance_m : 0.0;
  const Eigen::Vector2d offset = target.head<2>() - estimate.position.head<2>();
  GuidanceOutput out;
  out.distance_m = offset.norm();
  out.arrived = out.distance_m <= tol;
  // No leg while following: a later update() starts a fresh one from where the boat is.
  leg_start_.reset();
  crosstrack_integral_ms_ = 0.0;
  cross_track_m_ = 0.0;
  const double cruise = params_.cruise_speed_mps;
  const double gain_per_s = cruise / std::max(params_.slowdown_radius_m, 1e-3);
  // Within tolerance only the target's velocity: GPS noise on a pull of a few decimetres would swing the
  // wanted heading of a slow target from side to side.
  const double pull_m = std::max(0.0, out.distance_m - tol);
  Eigen::Vector2d wanted = target_v;
  if (pull_m > 0.0) wanted += (gain_per_s * pull_m / out.distance_m) * offset;
  if (wanted.norm() > cruise) wanted *= cruise / wanted.norm();
  desired_heading_rad_ = std::atan2(wanted.y(), wanted.x());
  const double heading_error = committed_error(wrap_pi(desired_heading_rad_ - estimate.heading_rad));
  double yaw_rate = heading_pid_.update(heading_error, dt_s);
  double speed = wanted.norm() * std::max(0.0, std::cos(heading_error));
  if (std::abs(heading_error) > kSlowAlignRad) speed = std::max(speed, params_.min_speed_mps);
  speed = std::clamp(speed, 0.0, cruise);
  if (params_.min_turn_radius_m > 0.0) {
    const double max_rate = speed / params_.min_turn_radius_m;
    yaw_rate = std::clamp(yaw_rate, -max_rate, max_rate);
  }
  out.command = SurgeYawCommand{speed, yaw_rate};
  return out;
}

GuidanceOutput SurfaceGuidance::update(const Pose& estimate, const Position& target, double tolerance_m,
                                       double dt_s) {
  const bool dt_ok = dt_s > 0.0 && std::isfinite(dt_s);
  const double tol = (tolerance_m > 0.0 && std::isfinite(tolerance_m)) ? tolerance_m : 0.0;
  const Eigen::Vector2d pos = estimate.position.head<2>();
  const Eigen::Vector2d goal = target.head<2>();
  GuidanceOutput out;
  out.distance_m = (goal - pos).norm();
  if (out.distance_m <= tol) {
    // Arrived: stop thrust; if the boat drifts out, the next approach starts a fresh leg from where it is.
    out.arrived = true;
    out.command = SurgeYawCommand{};
    reset();
    return out;
  }
  if (!leg_start_ || (goal - leg_target_).norm() > params_.new_leg_threshold_m) {
    leg_start_ = pos;
    leg_target_ = goal;
    crosstrack_integral_ms_ = 0.0;
  }
  // Leg geometry: along-track s and cross-track e (positive left of the leg direction).
  const Eigen::Vector2d start = *leg_start_;
  const Eigen::Vector2d leg = leg_target_ - start;
  const double leg_length_m = leg.norm();
  const Eigen::Vector2d dir = leg_length_m > 1e-6 ? Eigen::Vector2d(leg / leg_length_m)
                                                  : Eigen::Vector2d((goal - pos) / out.distance_m);
  const Eigen::Vector2d rel = pos - start;
  const double along_m = rel.dot(dir);
  cross_track_m_ = dir.x() * rel.y() - dir.y() * rel.x();
  const double lookahead_m = std::max(params_.lookahead_m, 1e-3);
  const double aim_along_m = std::clamp(along_m + lookahead_m, 0.0, leg_length_m);
  const Eigen::Vector2d aim = start + aim_along_m * dir;
  const Eigen::Vector2d to_aim = aim - pos;
  double desired = to_aim.norm() > 1e-9 ? std::atan2(to_aim.y(), to_aim.x()) : estimate.heading_rad;
  // Integral LOS: integrate only while close to the leg so that a large transient does not wind up.
  // Also only while roughly aligned with the leg and on it: integrating while coming about winds up a bias
  // that later steers the boat past the target.
  const double leg_heading = std::atan2(dir.y(), dir.x());
  const bool tracking = std::abs(wrap_pi(leg_heading - estimate.heading_rad)) < kTrackingRad && along_m > 0.0;
  if (!tracking) crosstrack_integral_ms_ = 0.0;
  if (dt_ok && tracking && params_.crosstrack_ki_per_s > 0.0 && std::abs(cross_track_m_) < lookahead_m) {
    crosstrack_integral_ms_ += cross_track_m_ * dt_s;
    const double limit_ms = lookahead_m / params_.crosstrack_ki_per_s;  // caps the correction at 45 degrees
    crosstrack_integral_ms_ = std::clamp(crosstrack_integral_ms_, -limit_ms, limit_ms);
  }
  // Boat left of the leg (e > 0) steers right (negative correction).
  desired = wrap_pi(desired - std::atan(params_.crosstrack_ki_per_s * crosstrack_integral_ms_ / lookahead_m));
  desired_heading_rad_ = desired;
  const double heading_error = committed_error(wrap_pi(desired - estimate.heading_rad));

  double yaw_rate = heading_pid_.update(heading_error, dt_s);
  // Speed schedule: slow near the target and while badly misaligned, but keep steerage way.
  double speed =
      params_.cruise_speed_mps * std::min(1.0, out.distance_m / std::max(params_.slowdown_radius_m, 1e-3));
  speed *= std::max(0.0, std::cos(heading_error));
  speed =
      std::clamp(speed, std::min(params_.min_speed_mps, params_.cruise_speed_mps), params_.cruise_speed_mps);
  if (params_.min_turn_radius_m > 0.0) {
    // If the target sits inside the turning circle on the side we would turn to, turning would orbit it:
    // go straight until it falls outside the circle, then turn.
    const double side = heading_error >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector2d left(-std::sin(estimate.heading_rad), std::cos(estimate.heading_rad));
    const Eigen::Vector2d centre = pos + side * params_.min_turn_radius_m * left;
    if ((goal - centre).norm() < params_.min_turn_radius_m && std::abs(heading_error) > 0.2) {
      yaw_rate = 0.0;
    }
    // The hull cannot turn tighter than its radius: command only what it can do.
    const double max_rate = speed / params_.min_turn_radius_m;
    yaw_rate = std::clamp(yaw_rate, -max_rate, max_rate);
  }

  out.command = SurgeYawCommand{speed, yaw_rate};
  return out;
}

}  // namespace flotilla::hal
