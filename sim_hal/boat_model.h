// Non-holonomic surface vessel: surge speed and yaw rate commands with limits, first-order responses and a
// minimum turning radius, pushed by the water current and by wind (leeway). Defaults: a Platypus Lutra.
#pragma once

#include "hal/angles.h"
#include "sim_hal/vehicle_model.h"

namespace flotilla::sim {

/// Physical parameters of BoatModel.
struct BoatParams {
  double max_speed_mps = 2.0;                     ///< surge limit through the water (no reverse)
  double max_yaw_rate_rps = hal::deg_to_rad(60);  ///< yaw rate limit, radians per second
  double min_turn_radius_m = 1.0;                 ///< |yaw rate| <= surge / radius; 0 lets it turn in place
  double speed_tau_s = 1.0;                       ///< first-order time constant of the surge response
  double yaw_tau_s = 0.4;                         ///< first-order time constant of the yaw-rate response
  double leeway = 0.03;                           ///< fraction of the wind velocity that drifts the hull
};

/// A boat on flat water at z = 0. Ground velocity = surge along the heading + current + leeway * wind.
class BoatModel final : public VehicleModel {
 public:
  /// A boat at rest at `start` with `heading_rad` (CCW from east).
  BoatModel(const BoatParams& params, const Eigen::Vector3d& start_m, double heading_rad);

  hal::MotionKind kind() const override { return hal::MotionKind::kSurface; }
  Status set_command(const hal::MotionCommand& command) override;
  void step(double dt_s, const Drift& drift) override;
  TrueState state() const override { return state_; }

  /// The parameters in use.
  const BoatParams& params() const { return params_; }

 private:
  BoatParams params_;
  hal::SurgeYawCommand command_;
  TrueState state_;
};

}  // namespace flotilla::sim
