#include "hal/guided_drive.h"

#include <cmath>
#include <variant>

namespace flotilla::hal {

GuidedDrive::Step GuidedDrive::move_to(const Pose& pose, const Position& target, double tolerance_m,
                                       double now_s, bool can_steer) {
  if (!target.allFinite() || !std::isfinite(tolerance_m) || tolerance_m < 0.0 || !can_steer) {
    stop();
    return Step{};
  }
  const double dt_s = last_move_s_ < 0.0 ? 0.0 : now_s - last_move_s_;
  last_move_s_ = now_s;
  const GuidanceOutput out = guidance_.update(pose, target, tolerance_m, dt_s);
  moving_ = !out.arrived;
  return Step{out.arrived ? MoveStatus::kArrived : MoveStatus::kMoving,
              std::get<SurgeYawCommand>(out.command)};
}

void GuidedDrive::stop() {
  guidance_.reset();
  moving_ = false;
  last_move_s_ = -1.0;
}

bool GuidedDrive::blind(bool can_steer) {
  if (!moving_ || can_steer) return false;
  guidance_.reset();
  return true;
}

}  // namespace flotilla::hal
