#include "hal/navio2/ms5611.h"

#include <string>

namespace flotilla::hal::navio2 {
namespace {

constexpr uint8_t kCmdReset = 0x1E;
constexpr uint8_t kCmdConvertD1 = 0x40;
constexpr uint8_t kCmdConvertD2 = 0x50;
constexpr uint8_t kCmdAdcRead = 0x00;
constexpr uint8_t kCmdPromRead = 0xA0;

}  // namespace

uint32_t ms5611_conversion_time_us(Ms5611Osr osr) {
  static constexpr uint32_t kTimes[] = {600, 1170, 2280, 4540, 9040};
  return kTimes[static_cast<uint8_t>(osr)];
}

uint8_t ms5611_crc4(const Ms5611Prom& prom) {
  Ms5611Prom p = prom;
  p[7] = static_cast<uint16_t>(p[7] & 0xFF00);
  uint16_t rem = 0;
  for (int i = 0; i < 16; ++i) {
    const uint16_t word = p[static_cast<size_t>(i >> 1)];
    rem = static_cast<uint16_t>(rem ^ ((i & 1) ? (word & 0xFF) : (word >> 8)));
    for (int bit = 0; bit < 8; ++bit) {
      rem = (rem & 0x8000) ? static_cast<uint16_t>((rem << 1) ^ 0x3000) : static_cast<uint16_t>(rem << 1);
    }
  }
  return static_cast<uint8_t>((rem >> 12) & 0x0F);
}

Ms5611Reading ms5611_compensate(const Ms5611Prom& prom, uint32_t d1, uint32_t d2) {
  const int64_t c1 = prom[1], c2 = prom[2], c3 = prom[3], c4 = prom[4], c5 = prom[5], c6 = prom[6];
  // Divisions by powers of two are arithmetic shifts (floor), as the datasheet's 2^n notation intends.
  const int64_t dt = static_cast<int64_t>(d2) - (c5 << 8);
  int64_t temp = 2000 + ((dt * c6) >> 23);
  int64_t off = (c2 << 16) + ((c4 * dt) >> 7);
  int64_t sens = (c1 << 15) + ((c3 * dt) >> 8);
  if (temp < 2000) {
    const int64_t t2 = (dt * dt) >> 31;
    const int64_t cold = (temp - 2000) * (temp - 2000);
    int64_t off2 = (5 * cold) >> 1;
    int64_t sens2 = (5 * cold) >> 2;
    if (temp < -1500) {
      const int64_t very_cold = (temp + 1500) * (temp + 1500);
      off2 += 7 * very_cold;
      sens2 += (11 * very_cold) >> 1;
    }
    temp -= t2;
    off -= off2;
    sens -= sens2;
  }
  const int64_t p = (((static_cast<int64_t>(d1) * sens) >> 21) - off) >> 15;
  return Ms5611Reading{static_cast<double>(p), static_cast<double>(temp) / 100.0};
}

Status Ms5611::reset(I2cBus& bus, uint8_t address) {
  const uint8_t reset = kCmdReset;
  if (Status s = bus.write_read(address, {&reset, 1}, {}); !s.ok())
    return Status::error("MS5611 reset: " + s.message());
  return Status{};
}

Result<std::unique_ptr<Ms5611>> Ms5611::open(I2cBus& bus, uint8_t address, Ms5611Osr osr) {
  using R = Result<std::unique_ptr<Ms5611>>;
  Ms5611Prom prom{};
  for (size_t i = 0; i < prom.size(); ++i) {
    const uint8_t cmd = static_cast<uint8_t>(kCmdPromRead + 2 * i);
    uint8_t word[2];
    if (Status s = bus.write_read(address, {&cmd, 1}, word); !s.ok()) {
      return R::failure("MS5611 PROM word " + std::to_string(i) + ": " + s.message());
    }
    prom[i] = static_cast<uint16_t>((word[0] << 8) | word[1]);
  }
  bool all_zero = true, all_ones = true;
  for (uint16_t w : prom) {
    all_zero = all_zero && w == 0;
    all_ones = all_ones && w == 0xFFFF;
  }
  if (all_zero || all_ones)
    return R::failure("MS5611 PROM reads all " + std::string(all_zero ? "0" : "1") + "s (no chip?)");
  const uint8_t crc = ms5611_crc4(prom);
  if (crc != (prom[7] & 0x0F)) {
    return R::failure("MS5611 PROM CRC " + std::to_string(prom[7] & 0x0F) + ", computed " +
                      std::to_string(crc));
  }
  return R(std::unique_ptr<Ms5611>(new Ms5611(bus, address, osr, prom)));
}

bool Ms5611::command(uint8_t cmd) {
  if (Status s = bus_.write_read(address_, {&cmd, 1}, {}); !s.ok()) {
    ++stats_.i2c_errors;
    last_error_ = s.message();
    return false;
  }
  return true;
}

std::optional<uint32_t> Ms5611::read_adc() {
  const uint8_t cmd = kCmdAdcRead;
  uint8_t raw[3];
  if (Status s = bus_.write_read(address_, {&cmd, 1}, raw); !s.ok()) {
    ++stats_.i2c_errors;
    last_error_ = s.message();
    return std::nullopt;
  }
  const uint32_t value = (static_cast<uint32_t>(raw[0]) << 16) | (raw[1] << 8) | raw[2];
  if (value == 0) {
    ++stats_.zero_adc;
    return std::nullopt;
  }
  return value;
}

std::optional<Ms5611Reading> Ms5611::update(uint64_t now_us) {
  const uint8_t osr_bits = static_cast<uint8_t>(static_cast<uint8_t>(osr_) << 1);
  switch (phase_) {
    case Phase::kIdle:
      if (command(kCmdConvertD2 | osr_bits)) {
        phase_ = Phase::kConvertingTemperature;
        started_us_ = now_us;
      }
      return std::nullopt;
    case Phase::kConvertingTemperature: {
      if (now_us - started_us_ < ms5611_conversion_time_us(osr_)) return std::nullopt;
      auto d2 = read_adc();
      phase_ = Phase::kIdle;
      if (!d2) return std::nullopt;
      d2_ = *d2;
      if (command(kCmdConvertD1 | osr_bits)) {
        phase_ = Phase::kConvertingPressure;
        started_us_ = now_us;
      }
      return std::nullopt;
    }
    case Phase::kConvertingPressure: {
      if (now_us - started_us_ < ms5611_conversion_time_us(osr_)) return std::nullopt;
      auto d1 = read_adc();
      phase_ = Phase::kIdle;
      if (!d1) return std::nullopt;
      ++stats_.readings;
      return ms5611_compensate(prom_, *d1, d2_);
    }
  }
  return std::nullopt;
}

}  // namespace flotilla::hal::navio2
