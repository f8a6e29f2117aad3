#include "sim_hal/sim_platform.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "hal/holonomic_guidance.h"
#include "hal/surface_guidance.h"
#include "sim_hal/model_registry.h"

namespace flotilla::sim {
namespace {

std::unique_ptr<hal::Guidance> make_guidance(hal::MotionKind kind, const SimConfig& c) {
  if (kind == hal::MotionKind::kSurface) {
    hal::SurfaceGuidanceParams p;
    p.cruise_speed_mps = c.boat_cruise_speed_mps;
    p.min_speed_mps = std::min(p.min_speed_mps, c.boat_cruise_speed_mps);
    p.min_turn_radius_m = c.boat.min_turn_radius_m;
    p.heading.output_limit = c.boat.max_yaw_rate_rps;
    return std::make_unique<hal::SurfaceGuidance>(p);
  }
  hal::HolonomicGuidanceParams p;
  p.max_speed_mps = c.quadcopter.max_speed_mps;
  p.max_climb_mps = c.quadcopter.max_climb_mps;
  p.max_accel_mps2 = c.quadcopter.max_accel_mps2;
  p.max_yaw_rate_rps = c.quadcopter.max_yaw_rate_rps;
  return std::make_unique<hal::HolonomicGuidance>(p);
}

SensorParams sensor_params(const SimConfig& c, hal::MotionKind kind) {
  SensorParams s = c.sensors;
  s.noisy_altitude = kind == hal::MotionKind::kHolonomic;
  return s;
}

}  // namespace

hal::Result<std::unique_ptr<SimPlatform>> SimPlatform::create(const SimConfig& config) {
  using R = hal::Result<std::unique_ptr<SimPlatform>>;
  if (Status s = validate_sim_config(config); !s.ok()) return R::failure(s.message());
  const ModelEntry* entry = find_model(config.model);
  std::unique_ptr<VehicleModel> model = entry->factory(config);
  std::unique_ptr<hal::Guidance> guidance = make_guidance(entry->kind, config);
  return std::unique_ptr<SimPlatform>(new SimPlatform(config, std::move(model), std::move(guidance)));
}

SimPlatform::SimPlatform(const SimConfig& config, std::unique_ptr<VehicleModel> model,
                         std::unique_ptr<hal::Guidance> guidance)
    : config_(config),
      model_(std::move(model)),
      guidance_(std::move(guidance)),
      environment_(config.environment, config.seed),
      sensors_(sensor_params(config, model_->kind()), config.seed, model_->state()) {
  control_every_ = std::max<int64_t>(1, std::llround(1.0 / (config_.control_hz * config_.step_s)));
  (void)model_->set_command(guidance_->stop_command());
}

void SimPlatform::sense(double now_s) {
  if (!std::isfinite(now_s)) return;
  if (!started_) {
    started_ = true;
    time_zero_s_ = now_s;
    return;
  }
  const double target_s = now_s - time_zero_s_;
  const double dt = config_.step_s;
  // Steps are counted, not accumulated, so virtual time has no rounding drift; 1e-9 s absorbs float error.
  const int64_t last_step = static_cast<int64_t>(std::floor(target_s / dt + 1e-9));
  while (steps_ < last_step) {
    if (steps_ % control_every_ == 0) control_update();
    environment_.step(dt);
    model_->step(dt, environment_.drift());
    ++steps_;
    sensors_.step(sim_time_s(), dt, model_->state());
  }
}

void SimPlatform::control_update() {
  if (!moving_) return;
  if (config_.command_timeout_s > 0.0 && sim_time_s() - last_move_call_s_ > config_.command_timeout_s) {
    // Like the Lutra e-board: no fresh command for a while, fail safe to neutral.
    stop();
    return;
  }
  const double control_dt = static_cast<double>(control_every_) * config_.step_s;
  const hal::GuidanceOutput out =
      target_velocity_ ? guidance_->follow(sensors_.estimate(),
                                           target_ + (sim_time_s() - last_move_call_s_) * *target_velocity_,
                                           *target_velocity_, tolerance_m_, control_dt)
                       : guidance_->update(sensors_.estimate(), target_, tolerance_m_, control_dt);
  arrived_ = out.arrived;
  // The guidance was built for this model's kind, so the command type always matches.
  if (Status s = model_->set_command(out.command); !s.ok()) std::abort();
}

double SimPlatform::distance_to(const hal::Position& target) const {
  const hal::Position d = target - sensors_.estimate().position;
  return model_->kind() == hal::MotionKind::kSurface ? d.head<2>().norm() : d.norm();
}

hal::MoveStatus SimPlatform::move_to(const hal::Position& target, double tolerance_m) {
  if (!target.allFinite() || !std::isfinite(tolerance_m) || tolerance_m < 0.0) return hal::MoveStatus::kError;
  if (!moving_ || (target - target_).norm() > 0.0 || tolerance_m != tolerance_m_) arrived_ = false;
  target_ = target;
  target_velocity_.reset();
  tolerance_m_ = tolerance_m;
  moving_ = true;
  last_move_call_s_ = sim_time_s();
  return distance_to(target) <= tolerance_m ? hal::MoveStatus::kArrived : hal::MoveStatus::kMoving;
}

hal::MoveStatus SimPlatform::follow(const hal::Position& target, const Eigen::Vector3d& velocity_mps,
                                    double tolerance_m) {
  if (!velocity_mps.allFinite()) return hal::MoveStatus::kError;
  const hal::MoveStatus status = move_to(target, tolerance_m);
  if (status != hal::MoveStatus::kError) target_velocity_ = velocity_mps;
  return status;
}

void SimPlatform::stop() {
  moving_ = false;
  arrived_ = false;
  guidance_->reset();
  (void)model_->set_command(guidance_->stop_command());
}

uint32_t SimPlatform::status() const {
  uint32_t s = hal::kStatusOk;
  if (moving_ && !arrived_) s |= hal::kStatusMoving;
  return s;
}

hal::Pose SimPlatform::true_pose_now() const {
  const TrueState t = model_->state();
  hal::Pose p;
  p.position = t.position_m;
  p.heading_rad = t.heading_rad;
  p.speed_mps = t.velocity_mps.head<2>().norm();
  return p;
}

}  // namespace flotilla::sim
