#include "verify/video/geometry.h"

#include <vector>

#include <gtest/gtest.h>

namespace flotilla::video {
namespace {

// Tests that a disk across the middle of the sight line blocks it, one beside it or behind the VIP does not,
// and that a tangent disk does (closed disks, unlike the onboard test's open ones).
TEST(GeometryTest, ClosedDisksBlock) {
  const Point2 photographer{0, 0}, vip{10, 0};
  const std::vector<Point2> across = {{5, 1.4}}, beside = {{5, 1.6}}, behind = {{12, 0}}, tangent = {{5, 2}};
  EXPECT_TRUE(line_of_sight_blocked(photographer, vip, across, 1.5));
  EXPECT_FALSE(line_of_sight_blocked(photographer, vip, beside, 1.5));
  EXPECT_FALSE(line_of_sight_blocked(photographer, vip, behind, 1.5));
  EXPECT_TRUE(line_of_sight_blocked(photographer, vip, tangent, 2.0));
}

// Tests that any one protector suffices and that no protectors never block.
TEST(GeometryTest, AnyProtectorBlocks) {
  const std::vector<Point2> protectors = {{5, 9}, {3, -0.5}};
  EXPECT_TRUE(line_of_sight_blocked({0, 0}, {10, 0}, protectors, 1.0));
  EXPECT_FALSE(line_of_sight_blocked({0, 0}, {10, 0}, {}, 100.0));
}

}  // namespace
}  // namespace flotilla::video
