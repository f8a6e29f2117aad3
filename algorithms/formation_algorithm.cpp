#include "algorithms/formation_algorithm.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "algorithms/algorithm_args.h"

namespace flotilla::algorithms {
namespace {

constexpr double kMaxPredictS = 60.0;
constexpr double kMaxDetectRangeM = 1e6;

// The slot velocity is the formation's change over this time when its inputs move at their velocities.
constexpr double kSlotVelocityDtS = 1.0;

}  // namespace

Status FormationAlgorithm::make_line(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out) {
  return make(FormationKind::kLine, args, out);
}

Status FormationAlgorithm::make_arc(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out) {
  return make(FormationKind::kArc, args, out);
}

Status FormationAlgorithm::make_onion(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out) {
  return make(FormationKind::kOnion, args, out);
}

Status FormationAlgorithm::make(FormationKind kind, const AlgorithmArgs& args,
                                std::unique_ptr<Algorithm>& out) {
  std::unique_ptr<FormationAlgorithm> a(new FormationAlgorithm());
  a->kind_ = kind;
  if (Status s = check_known_args(
          args, {"vip",         "photographer",  "protectors",   "buffer",          "distance",
                 "assign",      "hysteresis",    "predict_s",    "detect_range",    "detect_from",
                 "idle",        "tolerance",     "clearance",    "turn_radius",     "keep_speed",
                 "follow",      "follow_lead_s", "turn_stop",    "settle_vip",      "vip_clearance",
                 "ring_radius", "hold_standoff", "settle_mates", "avoid_horizon_s", "vip_horizon_s",
                 "hold_drift"});
      !s.ok()) {
    return s;
  }
  std::string vip, photographer;
  if (Status s = read_agent_id(args, "vip", vip); !s.ok()) return s;
  if (Status s = read_agent_id(args, "photographer", photographer); !s.ok()) return s;
  if (photographer == vip) return Status::error("photographer: \"" + vip + "\" is also the vip");
  if (Status s = read_agent_ids(args, "protectors", a->protectors_); !s.ok()) return s;
  for (const std::string& p : a->protectors_) {
    if (p == vip || p == photographer) {
      return Status::error("protectors: \"" + p + "\" is also the " + (p == vip ? "vip" : "photographer"));
    }
  }
  if (a->protectors_.size() > kMaxFormationSlots) {
    return Status::error("protectors: more than " + std::to_string(kMaxFormationSlots) + " agents");
  }
  if (Status s = read_double(args, "buffer", 0.001, kMaxFormationBufferM, a->params_.buffer_m); !s.ok())
    return s;
  if (Status s = read_double(args, "distance", 0.0, 0.999, a->params_.distance_fraction); !s.ok()) return s;
  size_t choice = a->assign_ == SlotAssignMode::kStatic ? 0 : 1;
  if (Status s = read_choice(args, "assign", {"static", "dynamic"}, choice); !s.ok()) return s;
  a->assign_ = choice == 0 ? SlotAssignMode::kStatic : SlotAssignMode::kDynamic;
  if (Status s = read_double(args, "hysteresis", 0.0, 1000.0, a->hysteresis_m_); !s.ok()) return s;
  if (Status s = read_double(args, "predict_s", 0.0, kMaxPredictS, a->predict_s_); !s.ok()) return s;
  if (args.contains("detect_range")) {
    double range = 0;
    if (Status s = read_double(args, "detect_range", 0.001, kMaxDetectRangeM, range); !s.ok()) return s;
    a->detect_range_m_ = range;
  }
  choice = a->detect_from_vip_only_ ? 1 : 0;
  if (Status s = read_choice(args, "detect_from", {"team", "vip"}, choice); !s.ok()) return s;
  a->detect_from_vip_only_ = choice == 1;
  choice = a->idle_hold_ ? 1 : 0;
  if (Status s = read_choice(args, "idle", {"ring", "hold"}, choice); !s.ok()) return s;
  a->idle_hold_ = choice == 1;
  if (Status s = read_double(args, "tolerance", 0.01, 1000.0, a->tolerance_m_); !s.ok()) return s;
  if (Status s = read_double(args, "hold_standoff", 0.0, kMaxFormationBufferM, a->hold_standoff_m_); !s.ok())
    return s;
  double hold_drift_m = 0.0;
  if (Status s = read_double(args, "hold_drift", 0.0, kMaxFormationBufferM, hold_drift_m); !s.ok()) return s;
  if (hold_drift_m > 0) a->station_.emplace(hold_drift_m, a->tolerance_m_);
  if (args.contains("ring_radius")) {
    double radius = 0;
    if (Status s = read_double(args, "ring_radius", 0.001, kMaxFormationBufferM, radius); !s.ok()) return s;
    a->ring_radius_m_ = radius;
  }
  if (Status s = read_double(args, "clearance", 0.0, 100.0, a->clearance_m_); !s.ok()) return s;
  double vip_clearance_m = a->clearance_m_;
  if (Status s = read_double(args, "vip_clearance", 0.0, 100.0, vip_clearance_m); !s.ok()) return s;
  CollisionAvoiderParams avoider;
  if (Status s = read_double(args, "turn_radius", 0.0, 100.0, avoider.turn_radius_m); !s.ok()) return s;
  if (Status s = read_bool(args, "keep_speed", avoider.lead_to_goal); !s.ok()) return s;
  choice = static_cast<size_t>(a->follow_);
  if (Status s = read_choice(args, "follow", {"none", "photographer", "all"}, choice); !s.ok()) return s;
  a->follow_ = static_cast<SlotFollowMode>(choice);  // listed in the enum's order
  if (Status s = read_double(args, "follow_lead_s", 0.0, kMaxPredictS, a->follow_lead_s_); !s.ok()) return s;
  if (Status s = read_bool(args, "turn_stop", avoider.may_stop); !s.ok()) return s;
  if (Status s = read_double(args, "avoid_horizon_s", 0.1, kMaxPredictS, avoider.horizon_s); !s.ok())
    return s;
  double vip_horizon_s = avoider.horizon_s;
  if (Status s = read_double(args, "vip_horizon_s", 0.1, kMaxPredictS, vip_horizon_s); !s.ok()) return s;
  if (Status s = read_bool(args, "settle_vip", a->settle_vip_); !s.ok()) return s;
  if (Status s = read_double(args, "settle_mates", 0.01, 1.0, a->settle_mates_); !s.ok()) return s;
  if (a->predict_s_ > 0) {
    TrackPredictorParams tp;
    tp.max_predict_s = kMaxPredictS;
    auto created = TrackPredictor::create(tp);
    if (!created.ok()) return Status::error("predict_s: " + created.error());
    a->predictor_ = std::move(created).value();
  }
  if (a->clearance_m_ > 0) {
    // Team-mates' disks stay smaller than the slot spacing, so a neighbour in its slot never covers ours;
    // with the turning model that holds for their settling disks, and on the way team-mates keep the full
    // clearance (GPS noise on both boats eats half a metre of a 1 m disk).
    const double slot_m = std::min(a->clearance_m_, 0.5 * a->params_.buffer_m);
    const bool turning = avoider.turn_radius_m > 0;
    const double mate_m = turning ? a->clearance_m_ : slot_m;
    // With the turning model the VIP keeps its disk even while settling into a slot near it, and
    // team-mates keep a smaller one (the slots are buffer apart); with straight lines that made boats
    // collide more (docs/PAPER.md), so there nothing is avoided while settling.
    std::vector<AvoidedAgent> agents = {
        {vip, vip_clearance_m, turning && a->settle_vip_ ? vip_clearance_m : 0.0, vip_horizon_s},
        {photographer, a->clearance_m_, 0.0}};
    for (const std::string& p : a->protectors_)
      agents.push_back({p, mate_m, turning ? a->settle_mates_ * slot_m : 0.0});
    a->traffic_ = TrafficAvoidance(std::move(agents), avoider);
  }
  a->vip_view_ = FleetView({vip, photographer});
  a->protector_view_ = FleetView(a->protectors_);
  out = std::move(a);
  return Status();
}

Status FormationAlgorithm::check_member(std::string_view agent_id) const {
  if (std::find(protectors_.begin(), protectors_.end(), agent_id) != protectors_.end()) return Status();
  return Status::error("protectors: this agent \"" + std::string(agent_id) + "\" is not in the list");
}

void FormationAlgorithm::publish(AlgorithmContext& ctx, int slot, bool protecting) {
  // Written only on change, so an unchanged formation sends nothing and builds no key strings.
  if (published_slot_ != slot) {
    (void)ctx.kb.set("agent." + ctx.agent_id + ".slot", kb::Value(int64_t{slot}));
    published_slot_ = slot;
  }
  if (published_protecting_ != protecting) {
    (void)ctx.kb.set("agent." + ctx.agent_id + ".protecting", kb::Value(int64_t{protecting ? 1 : 0}));
    published_protecting_ = protecting;
  }
}

void FormationAlgorithm::observe_photographer(AlgorithmContext& ctx, const Eigen::Vector2d& photographer_m) {
  if (!predictor_) return;
  const double t = vip_view_.time_s(ctx.kb, 1).value_or(ctx.now_s);
  if (last_sample_s_ && t <= *last_sample_s_) {
    if (t >= *last_sample_s_ - kDefaultTrackWindowS) return;  // nothing new
    predictor_->clear();  // the photographer's clock went back (restart): start a new track
  }
  if (!predictor_->add(t, photographer_m).ok()) {
    predictor_->clear();
    (void)predictor_->add(t, photographer_m);
  }
  last_sample_s_ = t;
}

Eigen::Vector2d FormationAlgorithm::aim_point(const Eigen::Vector2d& photographer_m) const {
  if (!predictor_ || predictor_->size() == 0) return photographer_m;
  auto predicted = predictor_->predict(predict_s_);
  return predicted.ok() ? predicted.value() : photographer_m;
}

bool FormationAlgorithm::update_protecting(kb::KnowledgeBase& kb, const Eigen::Vector2d& vip_m,
                                           const std::optional<Eigen::Vector2d>& photographer_m) {
  if (!photographer_m) return false;
  if (!detect_range_m_) return true;
  // Release only beyond detect_range + buffer so that a photographer on the boundary does not make the
  // formation flap between the guard ring and the line.
  const double range = *detect_range_m_ + (protecting_ ? params_.buffer_m : 0.0);
  double nearest = (*photographer_m - vip_m).norm();
  for (std::size_t i = 0; i < protector_view_.size() && !detect_from_vip_only_; ++i) {
    if (auto p = protector_view_.position_m(kb, i))
      nearest = std::min(nearest, (*photographer_m - *p).norm());
  }
  return nearest <= range;
}

void FormationAlgorithm::guard_ring(const Eigen::Vector2d& vip_m) {
  const std::size_t n = protectors_.size();
  const double radius = ring_radius_m_.value_or(
      std::max(params_.buffer_m, static_cast<double>(n) * params_.buffer_m / (2 * std::numbers::pi)));
  slots_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    slots_[i] = vip_m + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
}

int FormationAlgorithm::choose_slot(AlgorithmContext& ctx, const Eigen::Vector2d& own_m) {
  if (assign_ == SlotAssignMode::kStatic) return static_cast<int>(*self_index_);
  candidates_.clear();
  for (std::size_t i = 0; i < protectors_.size(); ++i) {
    std::optional<Eigen::Vector2d> p = i == *self_index_ ? own_m : protector_view_.position_m(ctx.kb, i);
    if (!p) continue;  // never heard of: it cannot take part
    const int claim =
        i == *self_index_ ? published_slot_.value_or(-1) : protector_view_.claimed_slot(ctx.kb, i);
    candidates_.push_back({protectors_[i], *p, claim});
  }
  auto decided = arbitrate_slot(ctx.agent_id, candidates_, slots_, hysteresis_m_);
  // Failure is only possible on non-finite knowledge; the static slot is the safe fallback.
  return decided.ok() ? decided.value().slot : static_cast<int>(*self_index_);
}

void FormationAlgorithm::slot_velocities(AlgorithmContext& ctx, const Eigen::Vector2d& vip_m,
                                         const Eigen::Vector2d& aim_m, bool formed) {
  slot_velocities_.assign(slots_.size(), Eigen::Vector2d::Zero());
  if (follow_ == SlotFollowMode::kNone) return;
  const Eigen::Vector2d vip_v =
      follow_ == SlotFollowMode::kAll ? vip_view_.velocity_mps(ctx.kb, 0) : Eigen::Vector2d::Zero();
  if (!formed) {  // the guard ring moves with the VIP
    slot_velocities_.assign(slots_.size(), vip_v);
    return;
  }
  const Eigen::Vector2d photographer_v = vip_view_.velocity_mps(ctx.kb, 1);
  auto later = compute_slots(kind_, params_, vip_m + kSlotVelocityDtS * vip_v,
                             aim_m + kSlotVelocityDtS * photographer_v, slots_.size());
  if (!later.ok() || later.value().size() != slots_.size()) return;  // degenerate: as still
  for (std::size_t i = 0; i < slots_.size(); ++i)
    slot_velocities_[i] = (later.value()[i] - slots_[i]) / kSlotVelocityDtS;
}

void FormationAlgorithm::move(AlgorithmContext& ctx, const Eigen::Vector2d& target_m,
                              const Eigen::Vector2d& velocity_mps) {
  const Eigen::Vector3d target(target_m.x(), target_m.y(), *altitude_m_);
  if (follow_ == SlotFollowMode::kNone || traffic_.detoured()) {
    (void)ctx.platform.move_to(target, tolerance_m_);
  } else {
    (void)ctx.platform.follow(target, Eigen::Vector3d(velocity_mps.x(), velocity_mps.y(), 0.0), tolerance_m_);
  }
}

void FormationAlgorithm::execute(AlgorithmContext& ctx) {
  const hal::Pose pose = ctx.platform.pose();
  if (!altitude_m_) altitude_m_ = pose.position.z();
  if (!start_m_) start_m_ = pose.position;
  if (!checked_member_ || (self_index_ && protectors_[*self_index_] != ctx.agent_id)) {
    checked_member_ = true;
    self_index_.reset();
    for (std::size_t i = 0; i < protectors_.size(); ++i) {
      if (protectors_[i] == ctx.agent_id) self_index_ = i;
    }
    if (!self_index_) {
      (void)ctx.kb.set("agent." + ctx.agent_id + ".algorithm.error",
                       kb::Value(std::string(name()) + ": " + check_member(ctx.agent_id).message()));
    }
  }
  const std::optional<Eigen::Vector2d> vip = vip_view_.position_m(ctx.kb, 0);
  if (!self_index_ || !vip) {
    if (!hold_m_) hold_m_ = pose.position;
    (void)ctx.platform.move_to(*hold_m_, tolerance_m_);
    publish(ctx, -1, false);
    return;
  }
  hold_m_.reset();

  const std::optional<Eigen::Vector2d> photographer = vip_view_.position_m(ctx.kb, 1);
  if (photographer) observe_photographer(ctx, *photographer);
  protecting_ = update_protecting(ctx.kb, *vip, photographer);
  bool formed = false;
  Eigen::Vector2d aim = Eigen::Vector2d::Zero();
  if (protecting_) {
    aim = aim_point(*photographer);
    auto slots = compute_slots(kind_, params_, *vip, aim, protectors_.size());
    if (slots.ok()) {
      slots_ = std::move(slots).value();
      formed = true;
    }
  }
  const Eigen::Vector2d own = pose.position.head<2>();
  if (!formed && idle_hold_) {
    // GAMS: a protector stays where it started until it knows whom to block, giving way to traffic (a
    // drifting VIP must not run into a protector holding its start).
    // With hold_standoff, a start the VIP's wandering has come near is held farther out, on the bearing the
    // protector has from the VIP now, so that it backs off before the VIP reaches it.
    Eigen::Vector2d hold = start_m_->head<2>();
    if ((hold - *vip).norm() < hold_standoff_m_) {
      const Eigen::Vector2d away = own - *vip;
      const Eigen::Vector2d dir =
          away.norm() > 1e-9 ? Eigen::Vector2d(away.normalized()) : Eigen::Vector2d::UnitX();
      hold = *vip + hold_standoff_m_ * dir;
    }
    if (station_ && !station_->should_return(ctx.now_s, own, hold)) {
      (void)ctx.platform.move_to(pose.position, tolerance_m_);  // stopped: the noise is not worth a turn
    } else {
      const Eigen::Vector2d s = traffic_.steer(ctx, own, hold);
      (void)ctx.platform.move_to(Eigen::Vector3d(s.x(), s.y(), *altitude_m_), tolerance_m_);
    }
    publish(ctx, -1, false);
    return;
  }
  if (station_) station_->reset();
  if (!formed) guard_ring(*vip);
  slot_velocities(ctx, *vip, aim, formed);

  const int slot = choose_slot(ctx, own);
  if (slot >= 0) {
    const auto i = static_cast<std::size_t>(slot);
    // With follow_lead_s the avoidance tests the way to where the slot will be that much later: a boat that
    // follows a slot (SurfaceGuidance::follow) heads for about slot + velocity x 4 s, not for the slot.
    const Eigen::Vector2d lead = follow_lead_s_ * slot_velocities_[i];
    const Eigen::Vector2d s = traffic_.steer(ctx, own, slots_[i] + lead);
    move(ctx, traffic_.detoured() ? s : Eigen::Vector2d(s - lead), slot_velocities_[i]);
  } else {
    (void)ctx.platform.move_to(pose.position, tolerance_m_);
  }
  publish(ctx, slot, formed);
}

}  // namespace flotilla::algorithms
