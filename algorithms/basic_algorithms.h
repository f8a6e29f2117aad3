// The built-in algorithms every vehicle has: null, hold, waypoints.
#pragma once

#include <vector>

#include "algorithms/algorithm.h"
#include "algorithms/traffic_avoidance.h"

namespace flotilla::algorithms {

/// "null": commands nothing (the platform keeps whatever it was last told; use hold to stay put).
class NullAlgorithm final : public Algorithm {
 public:
  static Status make(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out);
  std::string_view name() const override { return "null"; }
  void execute(AlgorithmContext&) override {}
};

/// "hold": keeps the vehicle at `position=x,y[,z]` (default: where it was when hold started),
/// within `tolerance` metres (default 1). With `avoid=A,B,...` it gives way to those agents by waiting:
/// while the way back to the position is not clear of them (TrafficAvoidance, traffic_avoidance.h:
/// keep-out disks of `clearance` metres, default 1.5, (0, 100], kept also near the position, since a
/// holding vehicle is always settling) it stops where it is instead of going on or dodging. With
/// `turn_radius` > 0 (metres, [0, 100]; a boat: its turning circle) the way tested is the turn it would
/// make. A boat holding station draws loops round its position; one that waits does not run them into the
/// boats forming round it.
class HoldAlgorithm final : public Algorithm {
 public:
  static Status make(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out);
  std::string_view name() const override { return "hold"; }
  void execute(AlgorithmContext& ctx) override;

 private:
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  bool has_target_ = false;
  double tolerance_m_ = 1.0;
  TrafficAvoidance traffic_;  // avoids nobody without avoid=
};

/// "waypoints": visits `points=x,y;x,y;...` in order within `tolerance` metres (default 1.5), then holds the
/// last one, or starts over if `loop=true`. Publishes agent.{id}.waypoint (index being approached) and
/// agent.{id}.waypoints.done (1 once the last point is reached without loop).
class WaypointsAlgorithm final : public Algorithm {
 public:
  static Status make(const AlgorithmArgs& args, std::unique_ptr<Algorithm>& out);
  std::string_view name() const override { return "waypoints"; }
  void execute(AlgorithmContext& ctx) override;

 private:
  std::vector<Eigen::Vector3d> points_;
  double tolerance_m_ = 1.5;
  bool loop_ = false;
  size_t next_ = 0;
  bool done_ = false;
};

}  // namespace flotilla::algorithms
