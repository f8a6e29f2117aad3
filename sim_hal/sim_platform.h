// The software-in-the-loop backend: a registered physics model + environment + sensor model, driven by the
// same hal guidance classes as the real vehicles. Time is virtual: sense(now_s) advances the physics in fixed
// steps up to now_s; nothing here reads a wall clock.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "hal/guidance.h"
#include "hal/platform.h"
#include "hal/result.h"
#include "sim_hal/environment.h"
#include "sim_hal/sensor_model.h"
#include "sim_hal/sim_config.h"
#include "sim_hal/vehicle_model.h"

namespace flotilla::sim {

/// hal::Platform over a simulated vehicle. pose() is the NOISY estimate; true_pose()/true_state() give the
/// truth for scoring and recording. Guidance runs inside the fixed stepping at sim.control_hz, so for a given
/// seed and the same move_to targets the trajectory does not depend on how often, or in what chunks, sense()
/// is called.
class SimPlatform final : public hal::Platform {
 public:
  /// Builds the model named by config.model; fails on an invalid config (see validate_sim_config).
  [[nodiscard]] static hal::Result<std::unique_ptr<SimPlatform>> create(const SimConfig& config);

  std::string_view name() const override { return "sim"; }

  /// Advances the simulation to virtual time `now_s` in steps of sim.step_s. The first call sets time zero
  /// (so the caller's clock may start anywhere); a time not after the current one does nothing.
  void sense(double now_s) override;

  /// Sets the target; the command changes at the next control instant. Reports kArrived when the estimate is
  /// within `tolerance_m` (horizontal for surface models, 3-D otherwise), kError for a non-finite target or a
  /// negative/non-finite tolerance (and the previous move goes on), else kMoving.
  hal::MoveStatus move_to(const hal::Position& target, double tolerance_m) override;

  /// move_to() for a target moving at `velocity_mps`: between calls the target is carried along at that
  /// velocity, and the guidance matches it (hal::Guidance::follow). A non-finite velocity is kError (and the
  /// previous move goes on).
  hal::MoveStatus follow(const hal::Position& target, const Eigen::Vector3d& velocity_mps,
                         double tolerance_m) override;

  /// Ends the move and commands neutral at once (boats drift, quadcopters brake to a hover).
  void stop() override;

  hal::Pose pose() const override { return sensors_.estimate(); }
  uint32_t status() const override;

  /// The true pose (no noise), for scoring and recording only; algorithms must use pose().
  std::optional<hal::Pose> true_pose() const override { return true_pose_now(); }
  /// The same, without the optional.
  hal::Pose true_pose_now() const;
  /// The full true state.
  TrueState true_state() const { return model_->state(); }
  /// Virtual seconds simulated since the first sense() call.
  double sim_time_s() const { return static_cast<double>(steps_) * config_.step_s; }
  /// The configuration in use.
  const SimConfig& config() const { return config_; }
  /// The motion kind of the model (which guidance drives it).
  hal::MotionKind kind() const { return model_->kind(); }

 private:
  SimPlatform(const SimConfig& config, std::unique_ptr<VehicleModel> model,
              std::unique_ptr<hal::Guidance> guidance);
  void control_update();
  double distance_to(const hal::Position& target) const;

  SimConfig config_;
  std::unique_ptr<VehicleModel> model_;
  std::unique_ptr<hal::Guidance> guidance_;
  Environment environment_;
  SensorModel sensors_;
  int64_t steps_ = 0;          // physics steps taken; virtual time = steps_ * step_s
  int64_t control_every_ = 1;  // physics steps per guidance update
  bool started_ = false;
  double time_zero_s_ = 0.0;  // caller's clock at the first sense()
  bool moving_ = false;       // a move_to target is active
  bool arrived_ = false;      // the last guidance update reported arrival
  hal::Position target_ = hal::Position::Zero();
  std::optional<Eigen::Vector3d> target_velocity_;  // set by follow(), cleared by move_to()
  double tolerance_m_ = 0.0;
  double last_move_call_s_ = 0.0;  // virtual time of the last move_to
};

}  // namespace flotilla::sim
