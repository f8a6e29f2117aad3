// Holonomic multirotor: tracks a velocity command with a first-order response under acceleration, speed and
// climb limits, with wind drag. Defaults: a small quadcopter of about 3 m/s.
#pragma once

#include "hal/angles.h"
#include "sim_hal/vehicle_model.h"

namespace flotilla::sim {

/// Physical parameters of QuadcopterModel.
struct QuadcopterParams {
  double max_speed_mps = 3.0;                     ///< horizontal ground-speed limit
  double max_climb_mps = 1.0;                     ///< vertical speed limit (up and down)
  double max_accel_mps2 = 2.0;                    ///< limit on |acceleration| (3-D), wind included
  double velocity_tau_s = 0.3;                    ///< first-order time constant of velocity tracking
  double max_yaw_rate_rps = hal::deg_to_rad(90);  ///< yaw-rate limit, radians per second
  double drag_per_s = 0.1;  ///< wind drag: acceleration = drag * (wind - velocity), horizontal
};

/// A quadcopter; the limits hold on the true state at every step: |a| <= max_accel, |v_xy| <= max_speed,
/// |v_z| <= max_climb.
class QuadcopterModel final : public VehicleModel {
 public:
  /// A quadcopter hovering at `start_m` with `heading_rad` (CCW from east).
  QuadcopterModel(const QuadcopterParams& params, const Eigen::Vector3d& start_m, double heading_rad);

  hal::MotionKind kind() const override { return hal::MotionKind::kHolonomic; }
  Status set_command(const hal::MotionCommand& command) override;
  void step(double dt_s, const Drift& drift) override;
  TrueState state() const override { return state_; }

  /// The parameters in use.
  const QuadcopterParams& params() const { return params_; }

 private:
  QuadcopterParams params_;
  hal::VelocityCommand command_;
  TrueState state_;
};

}  // namespace flotilla::sim
