#pragma once
/// @file
/// Keeps a vehicle's path to its goal clear of the other vehicles: a reactive, per-tick choice of heading
/// that the formation algorithms apply to the slot they chose (protection must never ram the VIP or a
/// team-mate). A sampled velocity-obstacle test, in the spirit of the dynamic window approach:
///
/// Each other vehicle is a KEEP-OUT disk (centre, radius r) moving at its published velocity. Each tick,
/// CollisionAvoider::steer():
///  1. pulls a goal that lies inside a keep-out disk back onto its rim (a slot a team-mate is crossing is
///     approached, not rammed); within `settle_m` of the (pulled) goal each disk shrinks to its
///     `settle_radius_m` (0: ignored, the default) and it goes straight there if none is in the way: a
///     vehicle settling into its slot next to a neighbour must not be pushed out of it by GPS noise (measured
///     with bench_formation: avoiding team-mates all the way in doubled the exposures and barely changed the
///     collisions), but a goal near the VIP is no reason to run into it;
///  2. tries headings fanned out from the bearing to the goal (0, +-step, +-2 step, ... +-180 degrees) at
///     `speed_mps`, and for each computes the closest approach to every obstacle over the time to the goal
///     plus `stopping_s` of coasting (at most `horizon_s`, or that disk's own KeepOut::horizon_s), both
///     moving in straight lines. A heading is SAFE if no obstacle comes closer than its radius;
///  3. picks the safe heading of least cost: its angle off the goal bearing plus `turn_cost` times its
///     change from the heading chosen last tick (hysteresis: GPS noise must not flip the detour from one
///     side to the other). A heading dead on the goal that is safe means no detour: the goal itself is
///     returned. If no heading is safe (already inside a disk, or hemmed in), the one with the largest worst
///     clearance is taken, which moves straight out of a disk the vehicle is in.
/// The target returned for a detour lies `lead_m` along the chosen heading (with `lead_to_goal`, as far as
/// the goal is if that is farther: guidance that slows down near its target then keeps on a detour the
/// speed it would have on the straight way, instead of crawling towards a point always lead_m ahead).
///
/// A boat cannot take a new heading at once: at rest facing away from its goal it comes about on a circle of
/// a few metres, and a straight-line test misses what that circle sweeps (docs/PAPER.md, "Why the boat
/// protectors collide"). With `turn_radius_m` > 0 and the vehicle's own heading and speed, each candidate is
/// the path the vehicle would follow instead: a turn the short way at speed / turn_radius_m until it points
/// along the candidate heading, then straight on, sampled every `sample_s`. It then also weighs STOPPING
/// (coasting to rest along its heading over `stopping_s`): when no heading is safe and stopping keeps
/// clearer, it stops (the target returned is its own position).
/// Positions are metres and velocities metres per second in the horizontal plane.

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace flotilla::algorithms {

/// One vehicle to keep clear of. A disk with a non-positive or non-finite radius or centre is ignored.
struct KeepOut {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;                                   ///< closest allowed approach of the two centres
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();  ///< its velocity, if known
  /// Closest allowed approach while settling (within settle_m of the goal); 0: not avoided then.
  double settle_radius_m = 0.0;
  /// Look this far ahead for this one, seconds (0: CollisionAvoiderParams::horizon_s); like that one,
  /// at most the time to the goal plus stopping_s.
  double horizon_s = 0.0;
};

/// Tuning of CollisionAvoider.
struct CollisionAvoiderParams {
  double speed_mps = 1.0;       ///< own speed assumed along every candidate heading
  double horizon_s = 4.0;       ///< look this far ahead (or less, to the time the goal is reached)
  double lead_m = 3.0;          ///< a detour target lies this far along the chosen heading
  bool lead_to_goal = false;    ///< ...or as far as the goal, if that is farther (file comment)
  int headings = 36;            ///< candidate headings around the circle (even, >= 4)
  double turn_cost = 0.5;       ///< cost per radian of changing the detour heading from the last tick's
  double memory_s = 1.0;        ///< the last heading counts for hysteresis only if chosen this recently
  double stopping_s = 1.5;      ///< a boat coasts on about this long after reaching its goal
  double settle_m = 2.0;        ///< within this distance of the goal, go straight to it (see file comment)
  double turn_radius_m = 0.0;   ///< radius of the vehicle's turns; 0: it takes any heading at once
  double turn_speed_mps = 0.4;  ///< speed it keeps while turning (at least; its own if faster)
  double sample_s = 0.1;        ///< time step of the sampled paths (turn_radius_m > 0)
  bool may_stop = true;         ///< turn_radius_m > 0: stopping is weighed too (file comment); false: never
};

/// The vehicle's own motion, for the turning model (CollisionAvoiderParams::turn_radius_m).
struct OwnMotion {
  double heading_rad = 0.0;  ///< radians CCW from east
  double speed_mps = 0.0;    ///< ground speed
};

/// What CollisionAvoider::steer() decided this tick.
struct SteerDecision {
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  ///< where to move this tick
  bool detour = false;                                 ///< the straight line to the goal was not safe
  bool safe = true;          ///< false if no heading kept every obstacle outside its radius
  double heading_rad = 0.0;  ///< the chosen heading (radians CCW from east)
};

/// Per-vehicle avoidance state (the last detour heading, for hysteresis).
class CollisionAvoider {
 public:
  explicit CollisionAvoider(const CollisionAvoiderParams& params = {}) : params_(params) {}

  /// The point to move to at time @p now_s on the way from @p own_m to @p goal_m around @p keep_outs.
  /// With @p motion (and turn_radius_m > 0) candidates are the turns the vehicle can make (file comment).
  SteerDecision steer(double now_s, const Eigen::Vector2d& own_m, const Eigen::Vector2d& goal_m,
                      const std::vector<KeepOut>& keep_outs, const std::optional<OwnMotion>& motion = {});

  /// Forgets the last heading.
  void reset() { last_.reset(); }

 private:
  struct Last {
    double heading_rad;
    double time_s;
  };
  // Worst (closest approach - radius), capped at 0, over considered_ of the path taking heading @p rad.
  double path_clearance(const Eigen::Vector2d& own_m, double rad, double horizon_s,
                        const std::optional<OwnMotion>& motion);
  // The same for stopping: coasting to rest along the own heading.
  double stop_clearance(const Eigen::Vector2d& own_m, double horizon_s, const OwnMotion& motion) const;
  CollisionAvoiderParams params_;
  std::optional<Last> last_;
  std::vector<KeepOut> considered_;    // this tick's keep-outs at the radius that applies (scratch)
  std::vector<Eigen::Vector2d> path_;  // a candidate's sampled path (scratch)
};

}  // namespace flotilla::algorithms
