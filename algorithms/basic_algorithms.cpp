#include "algorithms/basic_algorithms.h"

#include "algorithms/algorithm_args.h"
#include "algorithms/fleet_view.h"

namespace flotilla::algorithms {

Status NullAlgorithm::make(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out) {
  if (Status s = check_known_args(args, {}); !s.ok()) return s;
  out = std::make_unique<NullAlgorithm>();
  return Status();
}

Status HoldAlgorithm::make(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out) {
  auto a = std::make_unique<HoldAlgorithm>();
  if (Status s = check_known_args(args, {"position", "tolerance", "avoid", "clearance", "turn_radius"});
      !s.ok())
    return s;
  if (Status s = read_point(args, "position", a->target_, a->has_target_); !s.ok()) return s;
  if (Status s = read_double(args, "tolerance", 0.01, 1000, a->tolerance_m_); !s.ok()) return s;
  std::vector<std::string> ids;
  if (args.contains("avoid")) {
    if (Status s = read_agent_ids(args, "avoid", ids); !s.ok()) return s;
  } else if (args.contains("clearance") || args.contains("turn_radius")) {
    return Status::error(std::string(args.contains("clearance") ? "clearance" : "turn_radius") +
                         ": only with avoid=ID,... (whom to give way to)");
  }
  double clearance = kDefaultClearanceM;
  CollisionAvoiderParams avoider;
  if (Status s = read_double(args, "clearance", 0.001, 100.0, clearance); !s.ok()) return s;
  if (Status s = read_double(args, "turn_radius", 0.0, 100.0, avoider.turn_radius_m); !s.ok()) return s;
  std::vector<AvoidedAgent> agents;
  for (std::string& id : ids) agents.push_back({std::move(id), clearance, clearance});
  a->traffic_ = TrafficAvoidance(std::move(agents), avoider);
  out = std::move(a);
  return Status();
}

void HoldAlgorithm::execute(AlgorithmContext& ctx) {
  if (!has_target_) {
    target_ = ctx.platform.pose().position;
    has_target_ = true;
  }
  // Give way by waiting, never by dodging: measured, a VIP that took the avoider's detours ran into the
  // protectors forming round it (docs/PAPER.md, "A VIP that gives way"). With nobody to avoid, steer()
  // returns the position itself.
  const hal::Pose pose = ctx.platform.pose();
  const Eigen::Vector2d way = traffic_.steer(ctx, pose.position.head<2>(), target_.head<2>());
  if (traffic_.detoured()) {
    (void)ctx.platform.move_to(pose.position, tolerance_m_);
  } else {
    (void)ctx.platform.move_to(Eigen::Vector3d(way.x(), way.y(), target_.z()), tolerance_m_);
  }
}

Status WaypointsAlgorithm::make(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out) {
  auto a = std::make_unique<WaypointsAlgorithm>();
  if (Status s = check_known_args(args, {"points", "tolerance", "loop"}); !s.ok()) return s;
  if (Status s = read_points(args, "points", a->points_); !s.ok()) return s;
  if (Status s = read_double(args, "tolerance", 0.01, 1000, a->tolerance_m_); !s.ok()) return s;
  if (Status s = read_bool(args, "loop", a->loop_); !s.ok()) return s;
  out = std::move(a);
  return Status();
}

void WaypointsAlgorithm::execute(AlgorithmContext& ctx) {
  const std::string prefix = "agent." + ctx.agent_id + ".";
  const Eigen::Vector3d& target = points_[next_];
  if (ctx.platform.move_to(target, tolerance_m_) == hal::MoveStatus::kArrived && !done_) {
    if (next_ + 1 < points_.size()) {
      ++next_;
    } else if (loop_) {
      next_ = 0;
    } else {
      done_ = true;
      (void)ctx.kb.set(prefix + "waypoints.done", int64_t{1});
    }
  }
  auto index = ctx.kb.handle(prefix + "waypoint");
  if (ctx.kb.get_int(index) != static_cast<int64_t>(next_)) ctx.kb.set(index, static_cast<int64_t>(next_));
}

}  // namespace flotilla::algorithms
