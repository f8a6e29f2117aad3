// MS5611 barometer (Navio2: /dev/i2c-1 at 0x77): PROM calibration with its CRC-4, conversions, and the
// datasheet's first- and second-order compensation to pressure and temperature.
//
// Commands: reset 0x1E, convert D1 (pressure) 0x40|osr<<1, convert D2 (temperature) 0x50|osr<<1,
// ADC read 0x00 (24 bits, 0 if no conversion finished), PROM read 0xA0 + 2*i (16 bits, i = 0..7).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "hal/navio2/i2c_bus.h"
#include "hal/result.h"
#include "kb/status.h"

namespace flotilla::hal::navio2 {

/// Default MS5611 address with CSB low (Navio2).
inline constexpr uint8_t kMs5611Address = 0x77;

/// Oversampling ratio: more is slower and quieter.
enum class Ms5611Osr : uint8_t { k256 = 0, k512 = 1, k1024 = 2, k2048 = 3, k4096 = 4 };

/// Worst-case conversion time for `osr` in microseconds (datasheet: 0.60 .. 9.04 ms).
uint32_t ms5611_conversion_time_us(Ms5611Osr osr);

/// The 8 PROM words: 0 factory data, 1..6 coefficients C1..C6, 7 serial code with the CRC in its low 4 bits.
using Ms5611Prom = std::array<uint16_t, 8>;

/// The datasheet (AN520) CRC-4 over the PROM with the CRC nibble itself zeroed.
uint8_t ms5611_crc4(const Ms5611Prom& prom);

/// One compensated measurement.
struct Ms5611Reading {
  double pressure_pa = 0.0;
  double temperature_c = 0.0;
};

/// Converts raw D1 (pressure) and D2 (temperature) with the datasheet's integer formulas, including the
/// second-order correction below 20 C and below -15 C.
Ms5611Reading ms5611_compensate(const Ms5611Prom& prom, uint32_t d1, uint32_t d2);

/// Counters of an Ms5611.
struct Ms5611Stats {
  uint64_t readings = 0;
  uint64_t i2c_errors = 0;
  uint64_t zero_adc = 0;  ///< ADC read returned 0 (conversion not finished or interrupted); cycle restarted
};

/// Datasheet: after a reset the chip reloads its PROM within 2.8 ms; commands before that go unanswered.
inline constexpr uint32_t kMs5611ResetUs = 2800;

/// The driver: a non-blocking cycle of temperature then pressure conversions. Nothing here sleeps: a caller
/// on the loop thread sends reset(), comes back at least kMs5611ResetUs later for open(), then calls update()
/// from each tick (hal/navio2/barometer.h does exactly that).
class Ms5611 {
 public:
  /// Sends the reset command; wait kMs5611ResetUs before open(). Fails on an I2C error ("MS5611 reset: ...").
  static Status reset(I2cBus& bus, uint8_t address = kMs5611Address);

  /// Reads the PROM of a chip reset at least kMs5611ResetUs ago and checks its CRC. Fails on I2C errors, an
  /// all-zero or all-ones PROM (no chip), or a CRC mismatch ("MS5611 PROM CRC 3, computed 7").
  static Result<std::unique_ptr<Ms5611>> open(I2cBus& bus, uint8_t address = kMs5611Address,
                                              Ms5611Osr osr = Ms5611Osr::k4096);

  /// Advances the conversion cycle at `now_us` (monotonic microseconds); returns a reading each time a
  /// temperature + pressure pair completes. Never blocks: a conversion started by one call is read by the
  /// first call at least its conversion time later. A failed transfer is counted (stats().i2c_errors, message
  /// in last_error()) and restarts the cycle.
  std::optional<Ms5611Reading> update(uint64_t now_us);

  /// The calibration read at open.
  const Ms5611Prom& prom() const { return prom_; }
  /// Counters.
  const Ms5611Stats& stats() const { return stats_; }
  /// The message of the last failed transfer; empty if none failed.
  const std::string& last_error() const { return last_error_; }

 private:
  enum class Phase : uint8_t { kIdle, kConvertingTemperature, kConvertingPressure };
  Ms5611(I2cBus& bus, uint8_t address, Ms5611Osr osr, const Ms5611Prom& prom)
      : bus_(bus), address_(address), osr_(osr), prom_(prom) {}
  bool command(uint8_t cmd);
  std::optional<uint32_t> read_adc();

  I2cBus& bus_;
  uint8_t address_;
  Ms5611Osr osr_;
  Ms5611Prom prom_;
  Phase phase_ = Phase::kIdle;
  uint64_t started_us_ = 0;
  uint32_t d2_ = 0;
  Ms5611Stats stats_;
  std::string last_error_;
};

}  // namespace flotilla::hal::navio2
