// A test Platform that stays where it is put and remembers the last move_to (or follow) target.
#pragma once

#include <optional>

#include "hal/platform.h"

namespace flotilla::algorithms::testing {

/// Reports a settable pose; move_to() records its target and never moves the vehicle.
class RecordingPlatform final : public hal::Platform {
 public:
  explicit RecordingPlatform(const hal::Position& at = hal::Position::Zero()) { pose_.position = at; }
  std::string_view name() const override { return "recording"; }
  void sense(double) override {}
  hal::MoveStatus move_to(const hal::Position& target, double tolerance_m) override {
    velocity_.reset();
    target_ = target;
    tolerance_m_ = tolerance_m;
    return (target - pose_.position).norm() <= tolerance_m ? hal::MoveStatus::kArrived
                                                           : hal::MoveStatus::kMoving;
  }
  hal::MoveStatus follow(const hal::Position& target, const Eigen::Vector3d& velocity_mps,
                         double tolerance_m) override {
    const hal::MoveStatus status = move_to(target, tolerance_m);
    velocity_ = velocity_mps;
    return status;
  }
  void stop() override {}
  hal::Pose pose() const override { return pose_; }
  uint32_t status() const override { return hal::kStatusOk; }

  /// Puts the vehicle at @p at.
  void place(const hal::Position& at) { pose_.position = at; }
  /// The last target given to move_to, if any.
  const std::optional<hal::Position>& target() const { return target_; }
  /// The target velocity of the last call if it was follow(); nullopt after a move_to().
  const std::optional<Eigen::Vector3d>& velocity() const { return velocity_; }
  /// The last tolerance given to move_to.
  double tolerance_m() const { return tolerance_m_; }

 private:
  hal::Pose pose_;
  std::optional<hal::Position> target_;
  std::optional<Eigen::Vector3d> velocity_;
  double tolerance_m_ = 0.0;
};

}  // namespace flotilla::algorithms::testing
