// Tests of hal/guided_drive.h, the move_to/stop/failsafe rules the three guided boards share (their own
// suites test the same rules through each board's device I/O).
#include "hal/guided_drive.h"

#include <cmath>
#include <limits>
#include <tuple>

#include <gtest/gtest.h>

namespace flotilla::hal {
namespace {

Pose at_origin_facing_east() {
  Pose p;
  p.position = Position(0, 0, 0);
  p.heading_rad = 0.0;
  return p;
}

// Tests that a bad target or tolerance, or a board that cannot steer, is kError with a neutral command and
// no move under way; and that a good target starts a move forward.
TEST(GuidedDrive, RefusesWhatItCannotSteer) {
  GuidedDrive drive(SurfaceGuidanceParams{});
  const Pose pose = at_origin_facing_east();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [target, tolerance, can_steer] :
       {std::tuple{Position(nan, 0, 0), 1.0, true}, std::tuple{Position(20, 0, 0), -1.0, true},
        std::tuple{Position(20, 0, 0), nan, true}, std::tuple{Position(20, 0, 0), 1.0, false}}) {
    const GuidedDrive::Step step = drive.move_to(pose, target, tolerance, 1.0, can_steer);
    EXPECT_EQ(step.status, MoveStatus::kError);
    EXPECT_EQ(step.command.surge_mps, 0.0);
    EXPECT_EQ(step.command.yaw_rate_rps, 0.0);
    EXPECT_FALSE(drive.moving());
  }
  const GuidedDrive::Step step = drive.move_to(pose, Position(20, 0, 0), 1.0, 1.0, true);
  EXPECT_EQ(step.status, MoveStatus::kMoving);
  EXPECT_GT(step.command.surge_mps, 0.0);
  EXPECT_TRUE(drive.moving());
}

// Tests the failsafe: blind() is true only while a move is under way and the board cannot steer; the move
// still counts as under way until stop(); arriving ends it.
TEST(GuidedDrive, BlindOnlyWhileMoving) {
  GuidedDrive drive(SurfaceGuidanceParams{});
  const Pose pose = at_origin_facing_east();
  EXPECT_FALSE(drive.blind(false)) << "nothing under way";
  ASSERT_EQ(drive.move_to(pose, Position(20, 0, 0), 1.0, 1.0, true).status, MoveStatus::kMoving);
  EXPECT_FALSE(drive.blind(true));
  EXPECT_TRUE(drive.blind(false));
  EXPECT_TRUE(drive.moving());
  drive.stop();
  EXPECT_FALSE(drive.moving());
  EXPECT_FALSE(drive.blind(false));
  EXPECT_EQ(drive.move_to(pose, Position(0.5, 0, 0), 1.0, 2.0, true).status, MoveStatus::kArrived);
  EXPECT_FALSE(drive.moving());
}

}  // namespace
}  // namespace flotilla::hal
