#pragma once
/// @file
/// Steers an agent clear of a fixed list of other agents, read from the knowledge base each tick
/// (agent.{id}.location, .heading, .speed): the glue between the algorithms and CollisionAvoider
/// (collision_avoidance.h). An agent never avoids itself, so a list may include the agent running it.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "algorithms/algorithm.h"
#include "algorithms/collision_avoidance.h"
#include "algorithms/fleet_view.h"

namespace flotilla::algorithms {

/// Default keep-out radius around another vehicle, metres (three times the collision distance of the
/// mission outcome, for GPS noise on both positions).
inline constexpr double kDefaultClearanceM = 1.5;

class TrafficAvoidance {
 public:
  /// Avoids agents @p ids, agent i by @p radii_m[i] metres (a radius <= 0 ignores it), and by
  /// @p settle_radii_m[i] while settling into a goal (KeepOut::settle_radius_m; missing: 0, not then). A
  /// vehicle that turns on circles of @p turn_radius_m (> 0: a boat) is steered by the paths it can follow
  /// (CollisionAvoiderParams::turn_radius_m), from its own pose. @p lead_to_goal: detour targets as far
  /// ahead as the goal (CollisionAvoiderParams::lead_to_goal). @p may_stop: a turning vehicle may stop
  /// when no turn is safe (CollisionAvoiderParams::may_stop).
  TrafficAvoidance(std::vector<std::string> ids, std::vector<double> radii_m,
                   std::vector<double> settle_radii_m = {}, double turn_radius_m = 0.0,
                   bool lead_to_goal = false, bool may_stop = true);
  /// Avoids nobody.
  TrafficAvoidance() : TrafficAvoidance({}, {}) {}

  /// Where to move this tick on the way from @p own_m to @p goal_m, keeping clear of the known positions
  /// of the agents (unknown ones are skipped).
  Eigen::Vector2d steer(AlgorithmContext& ctx, const Eigen::Vector2d& own_m, const Eigen::Vector2d& goal_m);

  /// The last steer() returned a detour (or a stop), not the goal (perhaps pulled onto a disk's rim).
  bool detoured() const { return detoured_; }

 private:
  FleetView view_;
  std::vector<double> radii_m_;
  std::vector<double> settle_radii_m_;
  bool turning_ = false;
  bool detoured_ = false;
  std::vector<KeepOut> keep_outs_;
  CollisionAvoider avoider_;
};

}  // namespace flotilla::algorithms
