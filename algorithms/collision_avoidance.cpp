#include "algorithms/collision_avoidance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace flotilla::algorithms {
namespace {

constexpr double kTiny = 1e-9;

bool usable(const KeepOut& k) {
  return k.centre_m.allFinite() && k.velocity_mps.allFinite() && std::isfinite(k.radius_m) && k.radius_m > 0;
}

double wrap_pi(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

// Closest distance between a point leaving the origin at @p v and an obstacle starting at @p p moving at
// @p w, over [0, horizon_s].
double closest_approach(const Eigen::Vector2d& p, const Eigen::Vector2d& w, const Eigen::Vector2d& v,
                        double horizon_s) {
  const Eigen::Vector2d rel_v = w - v;
  const double speed2 = rel_v.squaredNorm();
  const double t = speed2 < kTiny ? 0.0 : std::clamp(-p.dot(rel_v) / speed2, 0.0, horizon_s);
  return (p + t * rel_v).norm();
}

// Worst (closest approach - radius), capped at 0, of a path sampled every dt_s (path[k] at k * dt_s), each
// keep-out over its own horizon_s.
double sampled_clearance(const std::vector<Eigen::Vector2d>& path, double dt_s,
                         const std::vector<KeepOut>& keep_outs) {
  double clearance = 0.0;
  for (const KeepOut& o : keep_outs) {
    const auto samples = std::min(path.size(), static_cast<std::size_t>(std::ceil(o.horizon_s / dt_s)) + 1);
    for (std::size_t k = 0; k < samples; ++k) {
      const Eigen::Vector2d obstacle = o.centre_m + (static_cast<double>(k) * dt_s) * o.velocity_mps;
      clearance = std::min(clearance, (path[k] - obstacle).norm() - o.radius_m);
    }
  }
  return clearance;
}

}  // namespace

double CollisionAvoider::path_clearance(const Eigen::Vector2d& own_m, double rad, double horizon_s,
                                        const std::optional<OwnMotion>& motion) {
  const double speed = std::max(params_.speed_mps, 0.1);
  if (!motion || params_.turn_radius_m <= 0) {
    const Eigen::Vector2d v = speed * Eigen::Vector2d(std::cos(rad), std::sin(rad));
    double clearance = 0.0;
    for (const KeepOut& o : considered_)
      clearance = std::min(clearance,
                           closest_approach(o.centre_m - own_m, o.velocity_mps, v, o.horizon_s) - o.radius_m);
    return clearance;
  }
  // Turn the short way at turn speed / radius until pointing along rad, then straight on at speed.
  const double dt = std::max(params_.sample_s, 0.01);
  const auto steps = static_cast<std::size_t>(std::ceil(horizon_s / dt));
  const double turn_speed = std::max(params_.turn_speed_mps, motion->speed_mps);
  const double rate = turn_speed / params_.turn_radius_m;
  const double turn = wrap_pi(rad - motion->heading_rad);
  double heading = motion->heading_rad, left = std::abs(turn);
  path_.assign(1, own_m);
  for (std::size_t k = 1; k <= steps; ++k) {
    double v = speed;
    if (left > 0) {
      const double step = std::min(left, rate * dt);
      heading += turn < 0 ? -step : step;
      left -= step;
      v = turn_speed;
    }
    path_.push_back(path_.back() + v * dt * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  }
  return sampled_clearance(path_, dt, considered_);
}

double CollisionAvoider::stop_clearance(const Eigen::Vector2d& own_m, double horizon_s,
                                        const OwnMotion& motion) const {
  // First-order slow-down, time constant stopping_s / 3: about 95 % of the way to rest by stopping_s.
  const double tau = std::max(params_.stopping_s / 3, 0.05);
  const double dt = std::max(params_.sample_s, 0.01);
  const auto steps = static_cast<std::size_t>(std::ceil(horizon_s / dt));
  const Eigen::Vector2d along(std::cos(motion.heading_rad), std::sin(motion.heading_rad));
  std::vector<Eigen::Vector2d> coast;
  coast.reserve(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    coast.push_back(own_m + motion.speed_mps * tau * (1 - std::exp(-t / tau)) * along);
  }
  return sampled_clearance(coast, dt, considered_);
}

SteerDecision CollisionAvoider::steer(double now_s, const Eigen::Vector2d& own_m,
                                      const Eigen::Vector2d& goal_m, const std::vector<KeepOut>& keep_outs,
                                      const std::optional<OwnMotion>& motion) {
  SteerDecision out;
  // 1. A goal inside a keep-out disk (its settling disk, if it has one: that is how close it may be once
  // there) moves onto its rim.
  Eigen::Vector2d goal = goal_m;
  for (const KeepOut& k : keep_outs) {
    if (!usable(k)) continue;
    const double radius = k.settle_radius_m > 0 ? std::min(k.radius_m, k.settle_radius_m) : k.radius_m;
    Eigen::Vector2d from_centre = goal - k.centre_m;
    if (from_centre.norm() >= radius) continue;
    if (from_centre.norm() < kTiny) from_centre = own_m - k.centre_m;
    if (from_centre.norm() < kTiny) from_centre = Eigen::Vector2d::UnitX();
    goal = k.centre_m + radius * from_centre.normalized();
  }
  out.target_m = goal;
  const Eigen::Vector2d to_goal = goal - own_m;
  const double distance = to_goal.norm();
  if (distance < kTiny) return out;
  const bool settling = distance < params_.settle_m;
  const double speed = std::max(params_.speed_mps, 0.1);
  const double to_goal_s = distance / speed + params_.stopping_s;
  double horizon = 0.0;  // the longest of the considered keep-outs' horizons
  considered_.clear();
  for (const KeepOut& k : keep_outs) {
    if (!usable(k)) continue;
    if (!settling) {
      considered_.push_back(k);
    } else if (k.settle_radius_m > 0 && std::isfinite(k.settle_radius_m)) {
      considered_.push_back(k);
      considered_.back().radius_m = std::min(k.radius_m, k.settle_radius_m);
    } else {
      continue;
    }
    double& h = considered_.back().horizon_s;
    h = std::min(h > 0 && std::isfinite(h) ? h : params_.horizon_s, to_goal_s);
    horizon = std::max(horizon, h);
  }
  if (considered_.empty()) return out;
  const double goal_rad = std::atan2(to_goal.y(), to_goal.x());
  out.heading_rad = goal_rad;
  const bool remember = last_ && now_s - last_->time_s <= params_.memory_s;

  // 2-3. Fan out from the goal bearing; lexicographic choice: safety (worst clearance, capped at 0), then
  // cost.
  const int n = std::max(4, params_.headings + params_.headings % 2);
  const double step = 2 * std::numbers::pi / n;
  double best_clearance = -std::numeric_limits<double>::infinity();
  double best_cost = std::numeric_limits<double>::infinity();
  double best_rad = goal_rad;
  for (int k = 0; k <= n / 2; ++k) {
    for (int sign : {-1, 1}) {  // starboard first: it wins ties
      if (sign > 0 && (k == 0 || k == n / 2)) continue;
      const double off = sign * k * step;
      const double rad = goal_rad + off;
      const double clearance = path_clearance(own_m, rad, horizon, motion);
      double cost = std::abs(off);
      if (remember && k != 0) cost += params_.turn_cost * std::abs(wrap_pi(rad - last_->heading_rad));
      const bool better =
          clearance > best_clearance + kTiny || (clearance > best_clearance - kTiny && cost < best_cost);
      if (better) {
        best_clearance = clearance;
        best_cost = cost;
        best_rad = rad;
      }
    }
  }
  out.safe = best_clearance >= -kTiny;
  out.heading_rad = best_rad;
  if (!out.safe && motion && params_.turn_radius_m > 0 && params_.may_stop) {
    const double stop = stop_clearance(own_m, horizon, *motion);
    if (stop > best_clearance + kTiny) {  // no turn is safe, and stopping keeps clearer
      out.detour = true;
      out.safe = stop >= -kTiny;
      out.heading_rad = motion->heading_rad;
      out.target_m = own_m;
      last_.reset();
      return out;
    }
  }
  if (best_rad == goal_rad && out.safe) {
    last_.reset();
    return out;
  }
  out.detour = true;
  const double lead = params_.lead_to_goal ? std::max(params_.lead_m, distance) : params_.lead_m;
  out.target_m = own_m + lead * Eigen::Vector2d(std::cos(best_rad), std::sin(best_rad));
  last_ = Last{best_rad, now_s};
  return out;
}

}  // namespace flotilla::algorithms
