#include "hal/platypus/platypus_platform.h"

#include <algorithm>
#include <cmath>

#include "hal/angles.h"
#include "hal/platypus/lutra_codec.h"

namespace flotilla::hal::platypus {
namespace {

std::string bad(const char* key, double value, const char* limit) {
  return std::string(key) + " " + std::to_string(value) + " " + limit;
}

}  // namespace

Status validate_platypus_config(const PlatypusConfig& c) {
  if (c.link.device.empty()) return Status::error("platypus.device must not be empty");
  if (!(c.full_thrust_speed_mps > 0.0))
    return Status::error(bad("platypus.full_thrust_speed_mps", c.full_thrust_speed_mps, "must be > 0"));
  if (!(c.full_turn_yaw_rate_rps > 0.0))
    return Status::error(bad("platypus.full_turn_yaw_rate_rps", c.full_turn_yaw_rate_rps, "must be > 0"));
  if (c.rudder_sign != 1.0 && c.rudder_sign != -1.0)
    return Status::error(bad("platypus.rudder_sign", c.rudder_sign, "must be 1 or -1"));
  if (!(c.fix_timeout_s > 0.0))
    return Status::error(bad("platypus.fix_timeout_s", c.fix_timeout_s, "must be > 0"));
  if (!(c.link.silent_after_s > 0.0))
    return Status::error(bad("platypus.silent_after_s", c.link.silent_after_s, "must be > 0"));
  if (!(c.link.reopen_interval_s > 0.0))
    return Status::error(bad("platypus.reopen_s", c.link.reopen_interval_s, "must be > 0"));
  if (!(c.battery_full_v > c.battery_empty_v)) {
    return Status::error(
        bad("platypus.battery_full_v", c.battery_full_v, "must exceed platypus.battery_empty_v"));
  }
  return Status{};
}

Result<std::unique_ptr<PlatypusPlatform>> PlatypusPlatform::create(const PlatypusConfig& config,
                                                                   const EnuFrame& frame) {
  if (Status s = validate_platypus_config(config); !s.ok()) {
    return Result<std::unique_ptr<PlatypusPlatform>>::failure(s.message());
  }
  return std::unique_ptr<PlatypusPlatform>(new PlatypusPlatform(config, frame));
}

PlatypusPlatform::PlatypusPlatform(const PlatypusConfig& config, const EnuFrame& frame)
    : config_(config), frame_(frame), link_(config.link), drive_(config.guidance) {
  command(0.0, 0.0);
}

void PlatypusPlatform::sense(double now_s) {
  now_s_ = now_s;
  link_.poll(now_s, /*timeout_ms=*/0);
  if (link_.connected() && !was_connected_ && config_.arm_on_connect) (void)link_.send(encode_arm());
  was_connected_ = link_.connected();
  const LutraTelemetry& t = link_.telemetry();
  if (const auto& fix = t.fix(); fix && now_s - fix->received_s <= config_.fix_timeout_s) {
    Position p = frame_.to_local(GeoPoint{fix->latitude_deg, fix->longitude_deg, frame_.origin().alt_m});
    p.z() = 0.0;  // a boat sits on the surface of the fleet frame
    pose_.position = p;
    pose_.speed_mps = fix->speed_mps;
    if (fix->course_deg && fix->speed_mps >= config_.min_course_speed_mps) {
      pose_.heading_rad = wrap_pi(deg_to_rad(90.0 - *fix->course_deg));
    }
    have_pose_ = true;
  }
  if (const auto& compass = t.heading_deg()) pose_.heading_rad = wrap_pi(deg_to_rad(90.0 - *compass));
  if (drive_.blind(fix_fresh() && !link_.board_silent(now_s))) command(0.0, 0.0);
  send_now();
}

bool PlatypusPlatform::fix_fresh() const {
  const auto& fix = link_.telemetry().fix();
  return have_pose_ && fix && now_s_ - fix->received_s <= config_.fix_timeout_s;
}

MoveStatus PlatypusPlatform::move_to(const Position& target, double tolerance_m) {
  const GuidedDrive::Step step =
      drive_.move_to(pose_, target, tolerance_m, now_s_, fix_fresh() && !link_.board_silent(now_s_));
  command(step.command.surge_mps, step.command.yaw_rate_rps);
  send_now();
  return step.status;
}

void PlatypusPlatform::stop() {
  drive_.stop();
  command(0.0, 0.0);
  send_now();
}

void PlatypusPlatform::command(double surge_mps, double yaw_rate_rps) {
  const double thrust = std::clamp(surge_mps / config_.full_thrust_speed_mps, -1.0, 1.0);
  const double turn = std::clamp(yaw_rate_rps / config_.full_turn_yaw_rate_rps, -1.0, 1.0);
  if (config_.drive == LutraDrive::kThrustRudder) {
    command_line_ = encode_thrust_rudder(thrust, config_.rudder_sign * turn);
  } else {
    // CCW (left) turn: right motor faster. Keep the turn when saturated by taking it from the thrust.
    const double t = std::clamp(thrust, -1.0 + std::abs(turn), 1.0 - std::abs(turn));
    command_line_ = encode_differential(t - turn, t + turn);
  }
}

void PlatypusPlatform::send_now() {
  if (link_.connected()) (void)link_.send(command_line_);  // failures close the link; counted there
}

double PlatypusPlatform::battery_percent() const {
  const auto& v = link_.telemetry().battery_v();
  if (!v) return -1.0;
  return std::clamp(
      (*v - config_.battery_empty_v) / (config_.battery_full_v - config_.battery_empty_v) * 100.0, 0.0,
      100.0);
}

uint32_t PlatypusPlatform::status() const {
  if (!link_.connected() || link_.board_silent(now_s_)) return kStatusFailed;
  uint32_t s = kStatusOk;
  if (!fix_fresh()) s |= kStatusReducedSensing;
  if (drive_.moving()) s |= kStatusMoving;
  return s;
}

}  // namespace flotilla::hal::platypus
