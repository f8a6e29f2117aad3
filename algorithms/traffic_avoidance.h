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

/// One agent to keep clear of (CollisionAvoider's KeepOut, by id).
struct AvoidedAgent {
  std::string id;
  double radius_m = kDefaultClearanceM;  ///< keep-out radius; <= 0 ignores the agent
  double settle_radius_m = 0.0;  ///< while settling into a goal (KeepOut::settle_radius_m; 0: not then)
  double horizon_s = 0.0;        ///< look-ahead for this one (KeepOut::horizon_s; 0: the avoider's)
};

class TrafficAvoidance {
 public:
  /// Avoids @p agents with @p params. A vehicle with params.turn_radius_m > 0 (a boat) is steered by the
  /// paths it can follow from its own pose (CollisionAvoiderParams::turn_radius_m).
  explicit TrafficAvoidance(std::vector<AvoidedAgent> agents, const CollisionAvoiderParams& params = {});
  /// Avoids nobody.
  TrafficAvoidance() : TrafficAvoidance(std::vector<AvoidedAgent>{}) {}

  /// Where to move this tick on the way from @p own_m to @p goal_m, keeping clear of the known positions
  /// of the agents (unknown ones are skipped).
  Eigen::Vector2d steer(AlgorithmContext& ctx, const Eigen::Vector2d& own_m, const Eigen::Vector2d& goal_m);

  /// The last steer() returned a detour (or a stop), not the goal (perhaps pulled onto a disk's rim).
  bool detoured() const { return detoured_; }

 private:
  std::vector<AvoidedAgent> agents_;
  FleetView view_;  // agents_' ids, in order
  bool turning_ = false;
  bool detoured_ = false;
  std::vector<KeepOut> keep_outs_;
  CollisionAvoider avoider_;
};

}  // namespace flotilla::algorithms
