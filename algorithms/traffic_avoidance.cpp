#include "algorithms/traffic_avoidance.h"

namespace flotilla::algorithms {

namespace {

std::vector<std::string> ids_of(const std::vector<AvoidedAgent>& agents) {
  std::vector<std::string> ids;
  ids.reserve(agents.size());
  for (const AvoidedAgent& a : agents) ids.push_back(a.id);
  return ids;
}

}  // namespace

TrafficAvoidance::TrafficAvoidance(std::vector<AvoidedAgent> agents, const CollisionAvoiderParams& params)
    : agents_(std::move(agents)),
      view_(ids_of(agents_)),
      turning_(params.turn_radius_m > 0),
      avoider_(params) {}

Eigen::Vector2d TrafficAvoidance::steer(AlgorithmContext& ctx, const Eigen::Vector2d& own_m,
                                        const Eigen::Vector2d& goal_m) {
  detoured_ = false;
  keep_outs_.clear();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AvoidedAgent& a = agents_[i];
    if (a.radius_m <= 0 || a.id == ctx.agent_id) continue;
    if (auto p = view_.position_m(ctx.kb, i))
      keep_outs_.push_back({*p, a.radius_m, view_.velocity_mps(ctx.kb, i), a.settle_radius_m, a.horizon_s});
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
