#include "algorithms/photographer_algorithms.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "algorithms/algorithm_args.h"
#include "algorithms/line_of_sight.h"

namespace flotilla::algorithms {
namespace {

// Reads avoid=ID,... (default @p fallback) and clearance=1.5 into the photographer's traffic avoidance.
Status read_avoidance(const AlgorithmArgs& args, std::vector<std::string> fallback, TrafficAvoidance& out) {
  std::vector<std::string> ids = std::move(fallback);
  if (args.contains("avoid")) {
    if (Status s = read_agent_ids(args, "avoid", ids); !s.ok()) return s;
  }
  double clearance = kDefaultClearanceM;
  if (Status s = read_double(args, "clearance", 0.0, 100.0, clearance); !s.ok()) return s;
  std::vector<AvoidedAgent> agents;
  for (std::string& id : ids) agents.push_back({std::move(id), clearance});
  out = TrafficAvoidance(std::move(agents));
  return Status();
}

// Seconds since the previous tick (0 on the first one or if the clock went back).
double tick_dt(std::optional<double>& last_s, double now_s) {
  const double dt = last_s && now_s > *last_s ? now_s - *last_s : 0.0;
  last_s = now_s;
  return dt;
}

}  // namespace

Status StalkAlgorithm::make(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out) {
  std::unique_ptr<StalkAlgorithm> a(new StalkAlgorithm());
  if (Status s = check_known_args(
          args, {"vip", "camera_range", "speed", "direction", "tolerance", "avoid", "clearance"});
      !s.ok()) {
    return s;
  }
  std::string vip;
  if (Status s = read_agent_id(args, "vip", vip); !s.ok()) return s;
  if (Status s = read_double(args, "camera_range", 0.1, 10000.0, a->camera_range_m_); !s.ok()) return s;
  if (Status s = read_double(args, "speed", 0.01, 100.0, a->speed_mps_); !s.ok()) return s;
  size_t direction = a->clockwise_ ? 0 : 1;
  if (Status s = read_choice(args, "direction", {"cw", "ccw"}, direction); !s.ok()) return s;
  a->clockwise_ = direction == 0;
  if (Status s = read_double(args, "tolerance", 0.01, 1000.0, a->tolerance_m_); !s.ok()) return s;
  if (Status s = read_avoidance(args, {vip}, a->traffic_); !s.ok()) return s;
  a->vip_view_ = FleetView({vip});
  out = std::move(a);
  return Status();
}

void StalkAlgorithm::execute(AlgorithmContext& ctx) {
  const hal::Pose pose = ctx.platform.pose();
  const double dt = tick_dt(last_s_, ctx.now_s);
  const std::optional<Eigen::Vector2d> vip = vip_view_.position_m(ctx.kb, 0);
  if (!vip) {
    if (!hold_m_) hold_m_ = pose.position;
    (void)ctx.platform.move_to(*hold_m_, tolerance_m_);
    return;
  }
  hold_m_.reset();
  const Eigen::Vector2d carrot =
      carrot_.advance_around(*vip, camera_range_m_, pose.position.head<2>(), clockwise_, speed_mps_, dt);
  const Eigen::Vector2d target = traffic_.steer(ctx, pose.position.head<2>(), carrot);
  (void)ctx.platform.move_to(Eigen::Vector3d(target.x(), target.y(), pose.position.z()), tolerance_m_);
}

Status FlankAlgorithm::make(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out) {
  std::unique_ptr<FlankAlgorithm> a(new FlankAlgorithm());
  if (Status s = check_known_args(args, {"vip", "protectors", "camera_range", "speed", "protect_radius",
                                         "tolerance", "avoid", "clearance"});
      !s.ok()) {
    return s;
  }
  std::string vip;
  std::vector<std::string> protectors;
  if (Status s = read_agent_id(args, "vip", vip); !s.ok()) return s;
  if (Status s = read_agent_ids(args, "protectors", protectors); !s.ok()) return s;
  if (std::find(protectors.begin(), protectors.end(), vip) != protectors.end()) {
    return Status::error("protectors: \"" + vip + "\" is also the vip");
  }
  if (Status s = read_double(args, "camera_range", 0.1, 10000.0, a->camera_range_m_); !s.ok()) return s;
  if (Status s = read_double(args, "speed", 0.01, 100.0, a->speed_mps_); !s.ok()) return s;
  if (Status s = read_double(args, "protect_radius", 0.0, 1000.0, a->protect_radius_m_); !s.ok()) return s;
  if (Status s = read_double(args, "tolerance", 0.01, 1000.0, a->tolerance_m_); !s.ok()) return s;
  std::vector<std::string> fallback = protectors;
  fallback.push_back(vip);
  if (Status s = read_avoidance(args, std::move(fallback), a->traffic_); !s.ok()) return s;
  a->vip_view_ = FleetView({vip});
  a->protectors_m_.reserve(protectors.size());
  a->protector_view_ = FleetView(std::move(protectors));
  out = std::move(a);
  return Status();
}

double FlankAlgorithm::choose_bearing(const Eigen::Vector2d& vip_m, const Eigen::Vector2d& own_m) const {
  const Eigen::Vector2d rel = own_m - vip_m;
  const double own = rel.squaredNorm() > 0 ? std::atan2(rel.y(), rel.x()) : 0.0;
  double best_rad = own;
  double best_clear = -std::numeric_limits<double>::infinity();
  double best_turn = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kFlankCandidates; ++k) {
    const double a = wrap_angle_rad(2 * std::numbers::pi * k / kFlankCandidates);
    const Eigen::Vector2d at = vip_m + camera_range_m_ * Eigen::Vector2d(std::cos(a), std::sin(a));
    const double clear =
        std::min(line_of_sight_clearance_m(at, vip_m, protectors_m_, protect_radius_m_), protect_radius_m_);
    const double turn = std::abs(wrap_angle_rad(a - own));
    if (clear > best_clear || (clear == best_clear && turn < best_turn)) {
      best_clear = clear;
      best_turn = turn;
      best_rad = a;
    }
  }
  return best_rad;
}

void FlankAlgorithm::execute(AlgorithmContext& ctx) {
  const hal::Pose pose = ctx.platform.pose();
  const double dt = tick_dt(last_s_, ctx.now_s);
  const std::optional<Eigen::Vector2d> vip = vip_view_.position_m(ctx.kb, 0);
  if (!vip) {
    if (!hold_m_) hold_m_ = pose.position;
    (void)ctx.platform.move_to(*hold_m_, tolerance_m_);
    return;
  }
  hold_m_.reset();
  protectors_m_.clear();
  for (std::size_t i = 0; i < protector_view_.size(); ++i) {
    if (auto p = protector_view_.position_m(ctx.kb, i)) protectors_m_.push_back(*p);
  }
  const Eigen::Vector2d own = pose.position.head<2>();
  goal_rad_ = choose_bearing(*vip, own);
  const Eigen::Vector2d carrot =
      carrot_.advance_toward(*vip, camera_range_m_, own, goal_rad_, speed_mps_, dt);
  const Eigen::Vector2d target = traffic_.steer(ctx, own, carrot);
  (void)ctx.platform.move_to(Eigen::Vector3d(target.x(), target.y(), pose.position.z()), tolerance_m_);
}

}  // namespace flotilla::algorithms
