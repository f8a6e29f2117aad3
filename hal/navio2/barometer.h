// Barometer: the Navio2's MS5611 as Navio2Platform runs it from sense() on the loop thread. It opens the I2C
// adapter, resets the chip, reads its PROM one tick later (the reset takes 2.8 ms) and then cycles
// temperature and pressure conversions, one step per tick: a conversion started by one sense() is read by
// the next (OSR 4096 takes 9.04 ms; at 10 Hz a reading every second tick). Nothing sleeps. A missing adapter,
// an absent chip, a bad PROM or a failed transfer drops the chip and tries again `kBarometerRetryS` later;
// meanwhile there is no current reading (Navio2Platform: kStatusReducedSensing), never a platform failure.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hal/navio2/i2c_bus.h"
#include "hal/navio2/ms5611.h"
#include "hal/result.h"

namespace flotilla::hal::navio2 {

/// ISA sea-level pressure, pascals: the default altimeter setting (QNH).
inline constexpr double kStandardPressurePa = 101325.0;
/// Seconds between attempts to bring up a missing or failed barometer.
inline constexpr double kBarometerRetryS = 2.0;
/// Conversions in a row that read back 0 (lost) before the chip is reset as failed.
inline constexpr uint64_t kBarometerMaxLostConversions = 3;

/// Pressure altitude in metres above the `qnh_pa` level by the ISA troposphere formula
/// h = 44330.8 m * (1 - (p / qnh)^0.190263), valid to 11 km. 0 at p = qnh; about +8.3 m per -100 Pa near sea
/// level.
double pressure_altitude_m(double pressure_pa, double qnh_pa = kStandardPressurePa);

/// Opens an I2C adapter by path (LinuxI2cBus::open on the board; tests give a fake chip).
using I2cOpener = std::function<Result<std::unique_ptr<I2cBus>>(const std::string& device)>;
/// The board's opener: LinuxI2cBus::open.
Result<std::unique_ptr<I2cBus>> open_linux_i2c(const std::string& device);

/// Settings of the barometer (keys navio2.baro_*).
struct BarometerConfig {
  std::string i2c_device = "/dev/i2c-1";  ///< navio2.baro_i2c; empty = the boat has no barometer
  uint8_t address = kMs5611Address;       ///< navio2.baro_address (0x77 with CSB low, 0x76 high)
  double qnh_pa = kStandardPressurePa;    ///< navio2.baro_qnh_pa, the reference of altitude_m
};

/// One barometer reading in SI units.
struct BaroSample {
  double pressure_pa = 0.0;
  double temperature_c = 0.0;
  double altitude_m = 0.0;  ///< pressure altitude above BarometerConfig::qnh_pa
  double time_s = 0.0;      ///< loop clock when the pressure conversion was read
};

/// Counters of a Barometer.
struct BarometerStats {
  uint64_t opens = 0;     ///< chips brought up (PROM read and checked)
  uint64_t failures = 0;  ///< adapter opens, resets, PROM reads and transfers that failed
  uint64_t readings = 0;
};

/// The MS5611 state machine. Loop-thread only; each update() does at most one reset, one PROM read (8 short
/// transfers) or one conversion step.
class Barometer {
 public:
  /// Uses `open` to reach `config.i2c_device` (at the first update()).
  Barometer(BarometerConfig config, I2cOpener open);

  /// Advances at `now_s` (the loop clock, seconds).
  void update(double now_s);

  /// The latest reading while the chip runs (none before its first reading, none after a failure, until a
  /// reopened chip reads again). A running chip reads every second update(), whatever the loop rate.
  const std::optional<BaroSample>& current() const { return latest_; }
  /// Why there is no chip now (the last failure, naming the device); empty while it runs.
  const std::string& problem() const { return problem_; }
  /// Counters.
  const BarometerStats& stats() const { return stats_; }

 private:
  enum class Phase : uint8_t { kClosed, kResetSent, kRunning };
  void fail(double now_s, const std::string& why);

  BarometerConfig config_;
  I2cOpener open_;
  Phase phase_ = Phase::kClosed;
  std::unique_ptr<I2cBus> bus_;
  std::unique_ptr<Ms5611> chip_;  // refers to *bus_: destroyed first
  double next_try_s_ = -1e300;
  double reset_s_ = 0.0;
  uint64_t lost_seen_ = 0;  // chip_->stats().zero_adc at its last reading
  std::optional<BaroSample> latest_;
  std::string problem_ = "not opened yet";
  BarometerStats stats_;
};

}  // namespace flotilla::hal::navio2
