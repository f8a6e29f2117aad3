#include "algorithms/traffic_avoidance.h"

namespace flotilla::algorithms {

namespace {

CollisionAvoider make_avoider(double turn_radius_m, bool lead_to_goal, bool may_stop) {
  CollisionAvoiderParams params;
  params.may_stop = may_stop;
  params.turn_radius_m = turn_radius_m;
  params.lead_to_goal = lead_to_goal;
  return CollisionAvoider(params);
}

}  // namespace

TrafficAvoidance::TrafficAvoidance(std::vector<std::string> ids, std::vector<double> radii_m,
                                   std::vector<double> settle_radii_m, double turn_radius_m,
                                   bool lead_to_goal, bool may_stop)
    : view_(std::move(ids)),
      radii_m_(std::move(radii_m)),
      settle_radii_m_(std::move(settle_radii_m)),
      turning_(turn_radius_m > 0),
      avoider_(make_avoider(turn_radius_m, lead_to_goal, may_stop)) {
  radii_m_.resize(view_.size(), 0.0);
  settle_radii_m_.resize(view_.size(), 0.0);
}

Eigen::Vector2d TrafficAvoidance::steer(AlgorithmContext& ctx, const Eigen::Vector2d& own_m,
                                        const Eigen::Vector2d& goal_m) {
  detoured_ = false;
  keep_outs_.clear();
  for (std::size_t i = 0; i < view_.size(); ++i) {
    if (radii_m_[i] <= 0 || view_.id(i) == ctx.agent_id) continue;
    if (auto p = view_.position_m(ctx.kb, i))
      keep_outs_.push_back({*p, radii_m_[i], view_.velocity_mps(ctx.kb, i), settle_radii_m_[i]});
  }
  if (keep_outs_.empty()) return goal_m;
  std::optional<OwnMotion> motion;
  if (turning_) {
    const hal::Pose pose = ctx.platform.pose();
    motion = OwnMotion{pose.heading_rad, pose.speed_mps};
  }
  const SteerDecision decision = avoider_.steer(ctx.now_s, own_m, goal_m, keep_outs_, motion);
  detoured_ = decision.detour;
  return decision.target_m;
}

}  // namespace flotilla::algorithms
