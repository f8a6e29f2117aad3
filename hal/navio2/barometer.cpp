#include "hal/navio2/barometer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace flotilla::hal::navio2 {

double pressure_altitude_m(double pressure_pa, double qnh_pa) {
  return 44330.8 * (1.0 - std::pow(pressure_pa / qnh_pa, 0.190263));
}

Result<std::unique_ptr<I2cBus>> open_linux_i2c(const std::string& device) {
  auto bus = LinuxI2cBus::open(device);
  if (!bus.ok()) return Result<std::unique_ptr<I2cBus>>::failure(bus.error());
  return std::unique_ptr<I2cBus>(std::move(bus).value());
}

Barometer::Barometer(BarometerConfig config, I2cOpener open)
    : config_(std::move(config)), open_(std::move(open)) {}

void Barometer::fail(double now_s, const std::string& why) {
  ++stats_.failures;
  problem_ = config_.i2c_device + ": " + why;
  chip_.reset();
  bus_.reset();
  latest_.reset();
  phase_ = Phase::kClosed;
  next_try_s_ = now_s + kBarometerRetryS;
}

void Barometer::update(double now_s) {
  switch (phase_) {
    case Phase::kClosed: {
      if (now_s < next_try_s_) return;
      auto bus = open_(config_.i2c_device);
      if (!bus.ok()) return fail(now_s, bus.error());
      bus_ = std::move(bus).value();
      if (Status s = Ms5611::reset(*bus_, config_.address); !s.ok()) return fail(now_s, s.message());
      phase_ = Phase::kResetSent;
      reset_s_ = now_s;
      return;
    }
    case Phase::kResetSent: {
      if (now_s - reset_s_ < kMs5611ResetUs * 1e-6) return;  // the PROM is still reloading
      auto chip = Ms5611::open(*bus_, config_.address);
      if (!chip.ok()) return fail(now_s, chip.error());
      chip_ = std::move(chip).value();
      lost_seen_ = 0;
      ++stats_.opens;
      problem_.clear();
      phase_ = Phase::kRunning;
      [[fallthrough]];  // start the first conversion at once
    }
    case Phase::kRunning: {
      const auto now_us = static_cast<uint64_t>(std::max(0.0, now_s) * 1e6);
      const std::optional<Ms5611Reading> r = chip_->update(now_us);
      if (chip_->stats().i2c_errors > 0) return fail(now_s, chip_->last_error());
      if (chip_->stats().zero_adc - lost_seen_ >= kBarometerMaxLostConversions)
        return fail(now_s, "MS5611 ADC read 0 for " + std::to_string(kBarometerMaxLostConversions) +
                               " conversions in a row");
      if (!r) return;
      lost_seen_ = chip_->stats().zero_adc;
      ++stats_.readings;
      latest_ = BaroSample{r->pressure_pa, r->temperature_c,
                           pressure_altitude_m(r->pressure_pa, config_.qnh_pa), now_s};
      return;
    }
  }
}

}  // namespace flotilla::hal::navio2
