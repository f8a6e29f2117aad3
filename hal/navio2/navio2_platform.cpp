#include "hal/navio2/navio2_platform.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hal/angles.h"

namespace flotilla::hal::navio2 {
namespace {

constexpr unsigned kPwmChannels = 14;
constexpr double kMinQnhPa = 80000.0;  // navio2.baro_qnh_pa bounds, as in daemon/config_table.cpp
constexpr double kMaxQnhPa = 110000.0;

std::string bad(const char* key, double value, const char* limit) {
  return std::string(key) + " " + std::to_string(value) + " " + limit;
}

}  // namespace

Status validate_navio2_config(const Navio2Config& c) {
  if (c.thrust_channel >= kPwmChannels)
    return Status::error(bad("navio2.thrust_channel", c.thrust_channel, "exceeds 13"));
  if (c.rudder_channel >= kPwmChannels)
    return Status::error(bad("navio2.rudder_channel", c.rudder_channel, "exceeds 13"));
  if (c.thrust_channel == c.rudder_channel) {
    return Status::error("navio2.rudder_channel " + std::to_string(c.rudder_channel) +
                         " equals navio2.thrust_channel");
  }
  if (!(c.esc_max_us > c.esc_min_us) || c.esc_min_us < 0.0) {
    return Status::error(bad("navio2.esc_max_us", c.esc_max_us, "must exceed navio2.esc_min_us (>= 0)"));
  }
  if (c.esc_max_us * 1000.0 > static_cast<double>(c.pwm_period_ns)) {
    return Status::error(bad("navio2.esc_max_us", c.esc_max_us, "exceeds the PWM period"));
  }
  if (!(c.servo_range_us >= 0.0) || c.servo_center_us - c.servo_range_us < 0.0) {
    return Status::error(bad("navio2.servo_range_us", c.servo_range_us, "must be in 0..servo_center_us"));
  }
  if (!(c.full_thrust_speed_mps > 0.0))
    return Status::error(bad("navio2.full_thrust_speed_mps", c.full_thrust_speed_mps, "must be > 0"));
  if (!(c.full_turn_yaw_rate_rps > 0.0))
    return Status::error(bad("navio2.full_turn_yaw_rate_rps", c.full_turn_yaw_rate_rps, "must be > 0"));
  if (c.rudder_sign != 1.0 && c.rudder_sign != -1.0)
    return Status::error(bad("navio2.rudder_sign", c.rudder_sign, "must be 1 or -1"));
  if (!(c.fix_timeout_s > 0.0))
    return Status::error(bad("navio2.fix_timeout_s", c.fix_timeout_s, "must be > 0"));
  if (c.baro.address != 0x76 && c.baro.address != 0x77)
    return Status::error("navio2.baro_address " + std::to_string(c.baro.address) +
                         " must be 0x76 (118) or 0x77 (119)");
  if (!(c.baro.qnh_pa >= kMinQnhPa && c.baro.qnh_pa <= kMaxQnhPa))
    return Status::error(bad("navio2.baro_qnh_pa", c.baro.qnh_pa, "must be in 80000..110000"));
  return Status{};
}

Result<std::unique_ptr<Navio2Platform>> Navio2Platform::create(const Navio2Config& config,
                                                               const EnuFrame& frame,
                                                               std::unique_ptr<SpiTransport> gps_spi,
                                                               I2cOpener open_i2c) {
  if (!gps_spi) return Result<std::unique_ptr<Navio2Platform>>::failure("navio2.spi_gps transport missing");
  return create(config, frame, std::make_unique<UbloxSpi>(std::move(gps_spi)), std::move(open_i2c));
}

Result<std::unique_ptr<Navio2Platform>> Navio2Platform::create(const Navio2Config& config,
                                                               const EnuFrame& frame,
                                                               std::unique_ptr<UbloxReceiver> gps,
                                                               I2cOpener open_i2c) {
  using R = Result<std::unique_ptr<Navio2Platform>>;
  if (Status s = validate_navio2_config(config); !s.ok()) return R::failure(s.message());
  if (!gps) return R::failure("navio2.gps receiver missing");
  auto a = SysfsPwm::open(config.pwm_root, config.thrust_channel, config.pwm_period_ns);
  if (!a.ok()) return R::failure(a.error());
  auto b = SysfsPwm::open(config.pwm_root, config.rudder_channel, config.pwm_period_ns);
  if (!b.ok()) return R::failure(b.error());
  auto p = std::unique_ptr<Navio2Platform>(new Navio2Platform(
      config, frame, std::move(gps), std::move(a).value(), std::move(b).value(), std::move(open_i2c)));
  p->command(0.0, 0.0);  // neutral pulses before the outputs turn on
  p->write_pulses();
  if (!p->lost_.empty()) return R::failure(p->lost_);
  if (Status s = p->out_a_->set_enabled(true); !s.ok()) return R::failure(s.message());
  if (Status s = p->out_b_->set_enabled(true); !s.ok()) return R::failure(s.message());
  // A receiver that is absent or unconfigured is silent (SPI: 0xFF; no fix, kStatusReducedSensing); a failed
  // transfer or write means the port itself is broken.
  if (Status s = p->gps_->enable_nav_pvt(); !s.ok()) return R::failure(s.message());
  return p;
}

Navio2Platform::Navio2Platform(const Navio2Config& config, const EnuFrame& frame,
                               std::unique_ptr<UbloxReceiver> gps, std::unique_ptr<SysfsPwm> a,
                               std::unique_ptr<SysfsPwm> b, I2cOpener open_i2c)
    : config_(config),
      frame_(frame),
      gps_(std::move(gps)),
      out_a_(std::move(a)),
      out_b_(std::move(b)),
      battery_(RcioAdc(config.adc_root), config.battery),
      baro_(config.baro.i2c_device.empty() ? nullptr
                                           : std::make_unique<Barometer>(config.baro, std::move(open_i2c))),
      drive_(config.guidance) {}

Navio2Platform::~Navio2Platform() {
  command(0.0, 0.0);
  write_pulses();  // best effort: outputs already gone just fail
}

void Navio2Platform::lose(const std::string& why) {
  if (lost_.empty()) lost_ = why;  // keep the first cause
}

void Navio2Platform::sense(double now_s) {
  now_s_ = now_s;
  const uint64_t port_failures = gps_->port_failures();
  const bool got_fix = gps_->poll();
  if (gps_->port_failures() != port_failures) lose(gps_->last_error());
  if (got_fix && gps_->latest()->usable()) {
    const NavPvt& n = *gps_->latest();
    Position p = frame_.to_local(GeoPoint{n.latitude_deg, n.longitude_deg, frame_.origin().alt_m});
    p.z() = 0.0;
    pose_.position = p;
    pose_.speed_mps = std::hypot(n.velocity_north_mps, n.velocity_east_mps);
    if (pose_.speed_mps >= config_.min_course_speed_mps) {
      pose_.heading_rad = std::atan2(n.velocity_north_mps, n.velocity_east_mps);
    }
    fix_s_ = now_s;
  }
  if (now_s - last_battery_s_ >= 1.0) {  // sysfs reads at 1 Hz are plenty for a battery
    last_battery_s_ = now_s;
    auto b = battery_.read();
    battery_reading_ = b.ok() ? std::optional<BatteryReading>(b.value()) : std::nullopt;
  }
  if (baro_) baro_->update(now_s);  // one step: a conversion started now is read at the next sense()
  if (drive_.blind(fix_fresh())) command(0.0, 0.0);
  write_pulses();
}

bool Navio2Platform::fix_fresh() const {
  return fix_s_ && now_s_ - *fix_s_ <= config_.fix_timeout_s;
}

MoveStatus Navio2Platform::move_to(const Position& target, double tolerance_m) {
  const GuidedDrive::Step step =
      drive_.move_to(pose_, target, tolerance_m, now_s_, fix_fresh() && lost_.empty());
  command(step.command.surge_mps, step.command.yaw_rate_rps);
  write_pulses();
  return step.status;
}

void Navio2Platform::stop() {
  drive_.stop();
  command(0.0, 0.0);
  write_pulses();
}

double Navio2Platform::esc_pulse_us(double throttle) const {
  if (config_.esc_reversible) {
    const double mid = 0.5 * (config_.esc_min_us + config_.esc_max_us);
    return mid + std::clamp(throttle, -1.0, 1.0) * 0.5 * (config_.esc_max_us - config_.esc_min_us);
  }
  return config_.esc_min_us + std::clamp(throttle, 0.0, 1.0) * (config_.esc_max_us - config_.esc_min_us);
}

void Navio2Platform::command(double surge_mps, double yaw_rate_rps) {
  const double thrust = std::clamp(surge_mps / config_.full_thrust_speed_mps, -1.0, 1.0);
  const double turn = std::clamp(yaw_rate_rps / config_.full_turn_yaw_rate_rps, -1.0, 1.0);
  if (config_.drive == PwmDrive::kThrustRudder) {
    thrust_us_ = esc_pulse_us(thrust);
    rudder_us_ = config_.servo_center_us + config_.rudder_sign * turn * config_.servo_range_us;
  } else {
    const double t = std::clamp(thrust, -1.0 + std::abs(turn), 1.0 - std::abs(turn));
    thrust_us_ = esc_pulse_us(t - turn);  // left
    rudder_us_ = esc_pulse_us(t + turn);  // right
  }
}

void Navio2Platform::write_pulses() {
  if (Status s = out_a_->set_pulse_us(thrust_us_); !s.ok()) lose(s.message());
  if (Status s = out_b_->set_pulse_us(rudder_us_); !s.ok()) lose(s.message());
}

double Navio2Platform::battery_percent() const {
  return battery_reading_ ? battery_reading_->percent : -1.0;
}

uint32_t Navio2Platform::status() const {
  if (!lost_.empty()) return kStatusFailed;
  uint32_t s = kStatusOk;
  if (!fix_fresh() || !battery_reading_ || (baro_ && !baro_->current())) s |= kStatusReducedSensing;
  if (drive_.moving()) s |= kStatusMoving;
  return s;
}

std::vector<SensorValue> Navio2Platform::sensor_values() const {
  if (!baro_ || !baro_->current()) return {};
  const BaroSample& b = *baro_->current();
  return {{"baro.pressure_pa", b.pressure_pa},
          {"baro.temperature_c", b.temperature_c},
          {"baro.altitude_m", b.altitude_m}};
}

}  // namespace flotilla::hal::navio2
