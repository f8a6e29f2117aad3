#pragma once
/// @file
/// The protector algorithms of the Paparazzi problem: "line", "arc" and "onion" zone-coverage formations
/// that put protectors between a VIP and a photographer (slot geometry: formation_slots.h, docs/GEOMETRY.md).
///
/// Arguments (algorithm.args.*):
///   vip=ID            required; the agent protected
///   photographer=ID   required; the agent kept from seeing the VIP
///   protectors=A,B,.. required, ordered; this agent must be one of them (static slot = its position here)
///   buffer=2          m, spacing between slots and onion layers, (0.001, 10000]
///   distance=0.5      fraction: slot 0 = distance*vip + (1-distance)*photographer, [0, 0.999]
///   assign=static     static (GAMS: slot index = position in protectors) or dynamic (slot_arbitration.h)
///   hysteresis=1      m, dynamic only: keep the published claims unless re-assigning saves more total travel
///   predict_s=0       s, [0, 60]: aim at where the photographer will be predict_s after its newest observed
///                     position (TrackPredictor over the positions this agent saw in its KB, timed by the
///                     photographer's agent.{id}.time, or by this agent's clock if that is unset)
///   detect_range=inf  m, (0, 1e6]: protect only once the photographer is within this distance of the VIP or
///                     of any protector; stop again when it is farther than detect_range + buffer from all
///   detect_from=team  team (the VIP or any protector) or vip (the VIP only, as in the paper)
///   idle=ring         while not protecting: ring (hold the guard ring below) or hold (stay where the
///                     algorithm started, as GAMS protectors do until the photographer is known)
///   ring_radius       m, (0, 10000]: the guard ring's radius (default below)
///   hold_standoff=0   m, [0, 10000], idle=hold only: a start closer than this to where the VIP is now is
///                     held this far from the VIP instead, on the protector's present bearing from it
///   hold_drift=0      m, [0, 10000], idle=hold only: > 0 keeps a boat stopped while its averaged GPS fix
///                     is within this distance of the point it holds, instead of coming about for every
///                     noisy fix outside the tolerance (StationKeeping, station_keeping.h); 0: as before
///   tolerance=1       m, arrival radius passed to move_to, [0.01, 1000]
///   clearance=1.5     m, [0, 100]: keep this far from the VIP and the photographer, and
///                     min(clearance, buffer/2) from every other protector (CollisionAvoider,
///                     collision_avoidance.h, on the last known positions); 0 turns avoidance off
///   vip_clearance=clearance  m, [0, 100]: the VIP's disk instead of clearance (only if clearance > 0)
///   turn_radius=0     m, [0, 100]: the radius this vehicle turns on (a boat: about 2.5); > 0 makes the
///                     avoidance test the turns it can make from its heading instead of straight lines
///   keep_speed=0      0/1 (false/true): 1 puts a detour's target as far ahead as the slot is (at least
///                     3 m), so a boat whose guidance slows down near its target keeps on a detour the
///                     speed it would have going straight (CollisionAvoiderParams::lead_to_goal)
///   turn_stop=1       0/1, turning model only: 1 lets a boat stop when no turn it can make is safe and
///                     stopping keeps clearer (CollisionAvoiderParams::may_stop); 0 never stops
///   settle_vip=1      0/1, turning model only: 1 keeps the VIP's full disk while settling into a slot
///                     (KeepOut::settle_radius_m); 0 ignores the VIP then, like team-mates without the model
///   settle_mates=0.8  fraction, [0.01, 1], turning model only: while settling into a slot a team-mate's
///                     disk is this fraction of min(clearance, buffer/2) (1: half the slot spacing, so that a
///                     neighbour in its slot still never covers ours)
///   follow=none       none, photographer or all: move to the slot with platform.follow() and the slot's
///                     velocity, so that guidance which can match a moving target (boats: SurfaceGuidance::
///                     follow) rides along with it instead of lagging; the velocity is how the slot moves
///                     when the photographer (all: and the VIP) move at their published velocities
///                     (agent.{id}.heading, .speed), by differencing the formation over 1 s; none (the
///                     default) calls move_to() as before. Detours and holding still use move_to().
///   avoid_horizon_s=4  s, [0.1, 60]: how far ahead the avoidance tests each candidate path (at most to the
///                     slot plus the coasting time; CollisionAvoiderParams::horizon_s)
///   vip_horizon_s=avoid_horizon_s  s, [0.1, 60]: the same for the VIP's disk alone (KeepOut::horizon_s): a
///                     boat that turns toward a VIP it can see 4 s ahead ends up facing it, stopped, with
///                     no turn out that keeps clear; the VIP holds or drifts, so a straight extrapolation
///                     of it stays good for longer than of the team-mates or the photographer
///   follow_lead_s=0   s, [0, 60], with follow: the avoidance tests the way to the slot plus its velocity
///                     times this (where a following boat heads; SurfaceGuidance: 4 s), not to the slot
///
/// Each tick: read the VIP's, the photographer's and the protectors' positions from the KB (this agent's own
/// from platform.pose()), compute the slots, choose this agent's slot, move_to it (keeping the altitude the
/// vehicle had when the algorithm started) by a path that steers clear of the other vehicles. While not
/// protecting (photographer unknown, out of detect_range, or on top of the VIP) protectors hold a GUARD RING
/// (idle=ring) or their start position (idle=hold). The guard ring:
/// slot i at angle 2*pi*i/n (from east) on a circle of radius ring_radius, by default
/// max(buffer, n*buffer/(2*pi)), around the VIP,
/// chosen the same way (static or dynamic). If the VIP's position is unknown the protector holds where it is.
/// Publishes agent.{id}.slot (int, -1 when none) and agent.{id}.protecting (0/1), each written only when it
/// changes. An agent that is not in the protectors list holds where it is, publishes slot -1 and writes the
/// reason to agent.{id}.algorithm.error once (the factory cannot check it: it is not told the agent id; see
/// check_member()).

#include <optional>
#include <string>
#include <vector>

#include "algorithms/algorithm.h"
#include "algorithms/fleet_view.h"
#include "algorithms/formation_slots.h"
#include "algorithms/slot_arbitration.h"
#include "algorithms/station_keeping.h"
#include "algorithms/track_predictor.h"
#include "algorithms/traffic_avoidance.h"

namespace flotilla::algorithms {

/// Whose published velocity moves the slot velocity passed to platform.follow() (argument follow).
enum class SlotFollowMode {
  kNone,          ///< move_to(), no velocity
  kPhotographer,  ///< the photographer's velocity only (the VIP counts as still)
  kAll,           ///< the photographer's and the VIP's
};

/// While settling into a slot, a team-mate keeps this fraction of its keep-out disk (argument settle_mates).
inline constexpr double kDefaultSettleMates = 0.8;

/// How a protector picks its slot.
enum class SlotAssignMode {
  kStatic,   ///< slot = index in the protectors list (GAMS)
  kDynamic,  ///< arbitrate_slot(): minimum travel with hysteresis and id priority
};

/// "line", "arc", "onion": a protector taking its slot of a zone-coverage formation.
class FormationAlgorithm final : public Algorithm {
 public:
  /// Factory entries for the three formation kinds; the errors name the argument.
  static Status make_line(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out);
  static Status make_arc(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out);
  static Status make_onion(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out);
  /// Builds a formation of @p kind from @p args.
  static Status make(FormationKind kind, const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out);

  std::string_view name() const override { return formation_kind_name(kind_); }
  void execute(AlgorithmContext& ctx) override;

  /// Fails, naming the protectors argument, if @p agent_id is not in the protectors list (for a caller that
  /// knows which agent will run the formation; execute() checks it too).
  Status check_member(std::string_view agent_id) const;

  /// The slot positions of the last tick (formation or guard ring), metres; for tests and logging.
  const std::vector<Eigen::Vector2d>& last_slots() const { return slots_; }

 private:
  FormationAlgorithm() = default;
  void publish(AlgorithmContext& ctx, int slot, bool protecting);
  bool update_protecting(kb::KnowledgeBase& kb, const Eigen::Vector2d& vip_m,
                         const std::optional<Eigen::Vector2d>& photographer_m);
  void observe_photographer(AlgorithmContext& ctx, const Eigen::Vector2d& photographer_m);
  Eigen::Vector2d aim_point(const Eigen::Vector2d& photographer_m) const;
  void guard_ring(const Eigen::Vector2d& vip_m);
  int choose_slot(AlgorithmContext& ctx, const Eigen::Vector2d& own_m);
  void slot_velocities(AlgorithmContext& ctx, const Eigen::Vector2d& vip_m, const Eigen::Vector2d& aim_m,
                       bool formed);
  void move(AlgorithmContext& ctx, const Eigen::Vector2d& target_m, const Eigen::Vector2d& velocity_mps);

  FormationKind kind_ = FormationKind::kLine;
  FormationParams params_;
  SlotAssignMode assign_ = SlotAssignMode::kStatic;
  double hysteresis_m_ = kDefaultSlotHysteresisM;
  double predict_s_ = 0.0;
  std::optional<double> detect_range_m_;    // nullopt: infinite
  bool detect_from_vip_only_ = false;       // detect_from=vip
  bool idle_hold_ = false;                  // idle=hold
  std::optional<Eigen::Vector3d> start_m_;  // where the algorithm started (idle=hold)
  std::optional<StationKeeping> station_;   // hold_drift > 0
  double tolerance_m_ = 1.0;
  double hold_standoff_m_ = 0.0;
  std::optional<double> ring_radius_m_;  // nullopt: max(buffer, n*buffer/(2*pi))
  double clearance_m_ = kDefaultClearanceM;
  SlotFollowMode follow_ = SlotFollowMode::kNone;
  double follow_lead_s_ = 0.0;
  bool settle_vip_ = true;
  double settle_mates_ = kDefaultSettleMates;
  std::vector<std::string> protectors_;

  FleetView vip_view_{{}};        // [0] = vip, [1] = photographer
  FleetView protector_view_{{}};  // in protectors order
  std::optional<TrackPredictor> predictor_;
  std::optional<double> last_sample_s_;
  std::optional<std::size_t> self_index_;
  bool checked_member_ = false;
  bool protecting_ = false;
  std::optional<Eigen::Vector3d> hold_m_;  // where to hold when the VIP is unknown or we are not a member
  std::optional<double> altitude_m_;
  std::vector<Eigen::Vector2d> slots_;
  std::vector<Eigen::Vector2d> slot_velocities_;  // follow != none: metres per second, as slots_
  std::vector<SlotCandidate> candidates_;
  TrafficAvoidance traffic_;
  std::optional<int> published_slot_;
  std::optional<bool> published_protecting_;
};

}  // namespace flotilla::algorithms
