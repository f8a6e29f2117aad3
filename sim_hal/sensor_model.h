// Simulated navigation sensors: GPS position with white noise plus a random-walk bias at a fixed update rate
// (the estimate holds between fixes), a compass heading with noise at its own rate, and a GPS ground speed.
#pragma once

#include <cstdint>
#include <random>

#include "hal/angles.h"
#include "hal/platform.h"
#include "sim_hal/vehicle_model.h"

namespace flotilla::sim {

/// Parameters of SensorModel.
struct SensorParams {
  double gps_sigma_m = 0.3;                       ///< white position noise per axis, metres (1 sigma)
  double gps_bias_walk = 0.01;                    ///< bias random walk per axis, metres per sqrt(second)
  double gps_rate_hz = 5.0;                       ///< position/speed fixes per second
  double heading_sigma_rad = hal::deg_to_rad(2);  ///< heading noise, radians (2 degrees)
  double heading_rate_hz = 10.0;                  ///< heading updates per second
  double speed_sigma_mps = 0.05;                  ///< ground-speed noise, metres per second
  bool noisy_altitude = false;  ///< add noise and bias on z too (flying vehicles); else z is true
};

/// Turns the true state into the estimate a real vehicle would have. Deterministic for a seed and a sequence
/// of step() calls; sample times are multiples of the rate periods counted from time zero.
class SensorModel {
 public:
  /// Sensors sampling `initial` at time zero, noise drawn from `seed`.
  SensorModel(const SensorParams& params, uint64_t seed, const TrueState& initial);

  /// Advances the bias by `dt_s` to time `t_s` and samples the sensors that are due at `t_s`.
  void step(double t_s, double dt_s, const TrueState& truth);

  /// The latest estimate (holds between updates).
  const hal::Pose& estimate() const { return estimate_; }
  /// Current GPS bias, metres (for tests and recording).
  const Eigen::Vector3d& gps_bias_m() const { return bias_m_; }

 private:
  void sample_gps(const TrueState& truth);
  void sample_heading(const TrueState& truth);

  SensorParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d bias_m_ = Eigen::Vector3d::Zero();
  hal::Pose estimate_;
  int64_t gps_samples_ = 0;
  int64_t heading_samples_ = 0;
};

}  // namespace flotilla::sim
