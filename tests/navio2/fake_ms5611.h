// FakeMs5611: a register-level MS5611 at the I2C bus boundary (no /dev/i2c-N on the build machine).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hal/navio2/i2c_bus.h"
#include "hal/navio2/ms5611.h"

namespace flotilla::hal::navio2::testing {

// The datasheet's example coefficients, factory word 0x0011 and the matching CRC nibble 3 in word 7.
inline constexpr Ms5611Prom kProm = {0x0011, 40127, 36924, 23317, 23282, 33464, 28312, 0x0003};

// A register-level MS5611 on an I2C bus: answers reset, PROM reads, conversions and ADC reads like the chip.
class FakeMs5611 final : public I2cBus {
 public:
  Status write_read(uint8_t address, std::span<const uint8_t> write, std::span<uint8_t> read) override {
    if (address != kMs5611Address || nack) return Status::error("I2C transfer to 0x77: Remote I/O error");
    if (write.size() != 1) return Status::error("fake expects one command byte");
    const uint8_t cmd = write[0];
    commands.push_back(cmd);
    if (cmd == 0x1E) {
      pending = 0;
    } else if (cmd >= 0xA0 && cmd <= 0xAE && read.size() == 2) {
      const uint16_t w = prom[(cmd - 0xA0) / 2];
      read[0] = static_cast<uint8_t>(w >> 8);
      read[1] = static_cast<uint8_t>(w);
    } else if ((cmd & 0xF0) == 0x40) {
      pending = d1;
    } else if ((cmd & 0xF0) == 0x50) {
      pending = d2;
    } else if (cmd == 0x00 && read.size() == 3) {
      read[0] = static_cast<uint8_t>(pending >> 16);  // 0 when no conversion was started, as on the chip
      read[1] = static_cast<uint8_t>(pending >> 8);
      read[2] = static_cast<uint8_t>(pending);
      pending = 0;
    }
    return Status{};
  }

  Ms5611Prom prom = kProm;
  uint32_t d1 = 9085466;
  uint32_t d2 = 8569150;
  uint32_t pending = 0;
  bool nack = false;
  std::vector<uint8_t> commands;
};

}  // namespace flotilla::hal::navio2::testing
