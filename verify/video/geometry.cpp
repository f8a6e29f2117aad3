#include "verify/video/geometry.h"

#include <algorithm>

#include <Eigen/Core>

#include "algorithms/line_of_sight.h"

namespace flotilla::video {

bool line_of_sight_blocked(Point2 photographer, Point2 vip, std::span<const Point2> protectors,
                           double radius) {
  const Eigen::Vector2d a(photographer.x, photographer.y), b(vip.x, vip.y);
  return std::any_of(protectors.begin(), protectors.end(), [&](Point2 q) {
    return algorithms::segment_point_distance_m(a, b, Eigen::Vector2d(q.x, q.y)) <= radius;
  });
}

}  // namespace flotilla::video
