// Navio2Platform: hal::Platform for a boat driven by a Raspberry Pi 3 + Navio2: position and velocity from
// the u-blox NAV-PVT over SPI or a UART, thrusters/rudder on RCIO PWM outputs, battery from the RCIO ADC
// power module, pressure, temperature and pressure altitude from the MS5611 barometer on I2C
// (sensor_values()). Heading comes from the GPS velocity direction (the MPU9250 is not used yet), so it only
// updates while moving. A PWM write or GPS SPI transfer or UART read that fails makes the platform lost
// (lost_reason(), kStatusFailed): hal::ReopeningPlatform then rebuilds it, which re-exports the channels and
// writes neutral before enabling.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hal/geodesy.h"
#include "hal/guided_drive.h"
#include "hal/navio2/barometer.h"
#include "hal/navio2/rcio_adc.h"
#include "hal/navio2/spi_device.h"
#include "hal/navio2/sysfs_pwm.h"
#include "hal/navio2/ublox_receiver.h"
#include "hal/navio2/ublox_spi.h"
#include "hal/platform.h"
#include "hal/result.h"
#include "hal/surface_guidance.h"

namespace flotilla::hal::navio2 {

/// How the outputs drive the boat.
enum class PwmDrive : uint8_t {
  kThrustRudder,  ///< an ESC on `thrust_channel` and a rudder servo on `rudder_channel`
  kDifferential,  ///< ESCs on `left_channel` (the thrust channel) and `right_channel` (the rudder channel)
};

/// Settings of a Navio2Platform (keys navio2.*; see docs/HARDWARE.md).
struct Navio2Config {
  std::filesystem::path pwm_root = "/sys/class/pwm/pwmchip0";  ///< navio2.pwm_root
  uint64_t pwm_period_ns = kServoPeriodNs;                     ///< navio2.pwm_period_ns
  PwmDrive drive = PwmDrive::kThrustRudder;                    ///< navio2.mode
  unsigned thrust_channel = 0;  ///< navio2.thrust_channel (left ESC in differential mode), 0..13
  unsigned rudder_channel = 1;  ///< navio2.rudder_channel (right ESC in differential mode), 0..13
  bool esc_reversible =
      false;  ///< true: 1500 us neutral, 1000..2000 both ways; false: 1000 us off .. 2000 us full
  double esc_min_us = 1000.0;
  double esc_max_us = 2000.0;
  double servo_center_us = 1500.0;
  double servo_range_us = 400.0;  ///< full rudder = centre +- range
  double full_thrust_speed_mps = 2.0;
  double full_turn_yaw_rate_rps = 1.0;
  double rudder_sign = 1.0;  ///< +1 if a longer servo pulse turns the boat left (CCW)
  double fix_timeout_s = 2.0;
  double min_course_speed_mps = 0.3;
  std::filesystem::path adc_root = "/sys/kernel/rcio/adc";  ///< navio2.adc_root
  BatteryConfig battery;
  BarometerConfig baro;  ///< navio2.baro_*; an empty i2c_device means no barometer
  SurfaceGuidanceParams guidance;
};

/// Checks the ranges of `config`; the message names the key, the value and the limit.
Status validate_navio2_config(const Navio2Config& config);

/// A Navio2 boat. Loop-thread only; GPS polls are bounded (UbloxSpi::kMaxChunksPerPoll,
/// UbloxSerial::kMaxReadsPerPoll) and never wait.
class Navio2Platform final : public Platform {
 public:
  /// Opens the PWM channels (exported if needed, neutral pulse written, then enabled), takes the receiver
  /// `gps` (UbloxSpi or UbloxSerial, navio2.gps) and asks it for NAV-PVT. Fails on an invalid config, a PWM
  /// error (naming the file; a channel the kernel has not created yet fails at once, see SysfsPwm::open) or
  /// a GPS port error. The barometer (`config.baro`, its adapter reached through `open_i2c`) comes up from
  /// sense(); a missing one is kStatusReducedSensing, never a failure here.
  [[nodiscard]] static Result<std::unique_ptr<Navio2Platform>> create(const Navio2Config& config,
                                                                      const EnuFrame& frame,
                                                                      std::unique_ptr<UbloxReceiver> gps,
                                                                      I2cOpener open_i2c = open_linux_i2c);
  /// The same with the Navio2's own receiver on SPI: `gps_spi` wrapped in a UbloxSpi.
  [[nodiscard]] static Result<std::unique_ptr<Navio2Platform>> create(const Navio2Config& config,
                                                                      const EnuFrame& frame,
                                                                      std::unique_ptr<SpiTransport> gps_spi,
                                                                      I2cOpener open_i2c = open_linux_i2c);
  /// Writes neutral pulses.
  ~Navio2Platform() override;

  std::string_view name() const override { return "navio2"; }
  /// Polls the GPS, reads the ADC at 1 Hz, advances the barometer one step, and rewrites the current pulses
  /// (so a vanished PWM chip is noticed while idle too).
  void sense(double now_s) override;
  /// Guidance toward `target`; kError (and neutral) with no fresh fix, a lost device or a bad target.
  MoveStatus move_to(const Position& target, double tolerance_m) override;
  void stop() override;
  Pose pose() const override { return pose_; }
  double battery_percent() const override;
  /// kStatusFailed once lost; kStatusReducedSensing without a fresh fix, a readable battery ADC, or (when one
  /// is configured) a current barometer reading.
  uint32_t status() const override;
  /// With a current barometer reading: baro.pressure_pa, baro.temperature_c and baro.altitude_m (pressure
  /// altitude above navio2.baro_qnh_pa, ISA); nothing otherwise.
  std::vector<SensorValue> sensor_values() const override;
  /// The first PWM write or GPS port transfer (SPI) or read (UART) that failed (a removed sysfs file, ENODEV,
  /// ESHUTDOWN, EIO, ...); empty while every output and the GPS work. The ADC is reopened at each read, so it
  /// never makes this set.
  std::string lost_reason() const override { return lost_; }

  /// Pulses written last, microseconds (thrust/left, rudder/right).
  double thrust_pulse_us() const { return thrust_us_; }
  double rudder_pulse_us() const { return rudder_us_; }
  /// The GPS read loop, for counters.
  const UbloxReceiver& gps() const { return *gps_; }
  /// The barometer, or null when none is configured; for counters and its problem().
  const Barometer* barometer() const { return baro_.get(); }

 private:
  Navio2Platform(const Navio2Config& config, const EnuFrame& frame, std::unique_ptr<UbloxReceiver> gps,
                 std::unique_ptr<SysfsPwm> a, std::unique_ptr<SysfsPwm> b, I2cOpener open_i2c);
  bool fix_fresh() const;
  double esc_pulse_us(double throttle) const;
  void command(double surge_mps, double yaw_rate_rps);
  void write_pulses();
  void lose(const std::string& why);

  Navio2Config config_;
  EnuFrame frame_;
  std::unique_ptr<UbloxReceiver> gps_;
  std::unique_ptr<SysfsPwm> out_a_;  // thrust or left
  std::unique_ptr<SysfsPwm> out_b_;  // rudder or right
  BatteryMonitor battery_;
  std::unique_ptr<Barometer> baro_;  // null: no barometer configured
  GuidedDrive drive_;
  std::optional<BatteryReading> battery_reading_;
  double last_battery_s_ = -1e9;
  Pose pose_;
  std::optional<double> fix_s_;
  double now_s_ = 0.0;
  std::string lost_;
  double thrust_us_ = 0.0;
  double rudder_us_ = 0.0;
};

}  // namespace flotilla::hal::navio2
