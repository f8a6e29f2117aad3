// Plane geometry for coverage: is the photographer's line of sight to the VIP blocked by a protector's disk?
// Works in any consistent length unit (metres in the renderer's truth, pixels in the analyzer). The distance
// is the onboard geometry's (algorithms::segment_point_distance_m); the disks are closed here (a protector
// exactly r from the sight line covers, as the paper's video analysis counted it) where the onboard test
// uses open ones: the two differ only on that boundary, which footage never hits but the synthetic crossing
// scenario does by construction.
#pragma once

#include <span>

namespace flotilla::video {

/// A 2-D point or vector in one consistent unit (metres or pixels).
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// True if the segment photographer->vip comes within `radius` of at least one protector (closed disks).
/// With no protectors the VIP is never covered.
[[nodiscard]] bool line_of_sight_blocked(Point2 photographer, Point2 vip, std::span<const Point2> protectors,
                                         double radius);

}  // namespace flotilla::video
