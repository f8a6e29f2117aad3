// The shared guidance contract: turns move_to(target, tolerance) into actuator-level motion commands from the
// ESTIMATED pose. The sim backend and the real boats run the same classes (SurfaceGuidance,
// HolonomicGuidance).
#pragma once

#include <cstdint>
#include <variant>

#include <Eigen/Core>

#include "hal/platform.h"

namespace flotilla::hal {

/// How a vehicle can move, which decides the guidance law and the command type.
enum class MotionKind : uint8_t {
  kSurface,    ///< non-holonomic (boat): surge speed and yaw rate
  kHolonomic,  ///< holonomic (quadcopter): velocity vector
};

/// Command for a non-holonomic vehicle.
struct SurgeYawCommand {
  double surge_mps = 0.0;     ///< forward speed through the water, metres per second
  double yaw_rate_rps = 0.0;  ///< yaw rate, radians per second, counter-clockwise positive
};

/// Command for a holonomic vehicle.
struct VelocityCommand {
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< ENU velocity, metres per second
  double yaw_rate_rps = 0.0;                               ///< yaw rate, radians per second, CCW positive
};

/// One of the two command types, matching the vehicle's MotionKind.
using MotionCommand = std::variant<SurgeYawCommand, VelocityCommand>;

/// What one guidance update produces.
struct GuidanceOutput {
  MotionCommand command;    ///< what to send to the actuators now
  bool arrived = false;     ///< the estimate is within tolerance of the target (the command is a stop)
  double distance_m = 0.0;  ///< distance from the estimate to the target (horizontal for surface vehicles)
};

/// A guidance law: pure computation, fed with the estimated pose and the time since the previous update.
/// @see SurfaceGuidance, HolonomicGuidance
class Guidance {
 public:
  Guidance() = default;
  Guidance(const Guidance&) = delete;
  Guidance& operator=(const Guidance&) = delete;
  virtual ~Guidance() = default;

  /// The command type this law produces.
  virtual MotionKind kind() const = 0;

  /// Computes the command toward `target` given `estimate`.
  /// @param tolerance_m arrival radius in metres; non-positive or non-finite values count as 0.
  /// @param dt_s seconds since the previous update; non-positive or non-finite values freeze integrators.
  [[nodiscard]] virtual GuidanceOutput update(const Pose& estimate, const Position& target,
                                              double tolerance_m, double dt_s) = 0;

  /// Computes the command toward a `target` that moves at `target_velocity_mps` (ENU, metres per second),
  /// so that the vehicle keeps station on it instead of lagging behind it. Laws without a moving-target
  /// mode keep this default, which ignores the velocity (update()).
  [[nodiscard]] virtual GuidanceOutput follow(const Pose& estimate, const Position& target,
                                              const Eigen::Vector3d& target_velocity_mps, double tolerance_m,
                                              double dt_s) {
    (void)target_velocity_mps;
    return update(estimate, target, tolerance_m, dt_s);
  }

  /// The neutral command of this vehicle kind (zero thrust / hover).
  virtual MotionCommand stop_command() const = 0;

  /// Forgets the current leg and all controller state (call on stop()).
  virtual void reset() = 0;
};

}  // namespace flotilla::hal
