// The move_to / stop / failsafe semantics every guided surface board shares (Platypus, Navio2, DroneCAN),
// so that a board supplies only its device I/O and its actuator mapping (surge and yaw rate to thrust,
// rudder or PWM). A board calls move_to()/stop() from its own and blind() at every sense(), and sends the
// command they give.
#pragma once

#include "hal/guidance.h"
#include "hal/platform.h"
#include "hal/surface_guidance.h"

namespace flotilla::hal {

class GuidedDrive {
 public:
  explicit GuidedDrive(const SurfaceGuidanceParams& params) : guidance_(params) {}

  /// What a move_to() asks the board to do now.
  struct Step {
    MoveStatus status = MoveStatus::kError;
    SurgeYawCommand command;  ///< neutral (zero) unless moving
  };

  /// Guidance from the estimated `pose` toward `target`, with the time since the previous move_to(). A
  /// non-finite or negative target or tolerance, or `can_steer` false (no fresh fix, the device silent or
  /// lost), stops instead: kError and a neutral command.
  Step move_to(const Pose& pose, const Position& target, double tolerance_m, double now_s, bool can_steer);

  /// Forgets the leg; the board sends a neutral command.
  void stop();

  /// The failsafe, at every sense(): true when a move is under way but the board can no longer steer; the
  /// guidance is then reset and the board must command neutral (it cannot steer blind). The move still counts
  /// as under way (status kStatusMoving) until the next move_to() or stop().
  bool blind(bool can_steer);

  /// A move_to() is under way and has not arrived.
  bool moving() const { return moving_; }

 private:
  SurfaceGuidance guidance_;
  double last_move_s_ = -1.0;
  bool moving_ = false;
};

}  // namespace flotilla::hal
