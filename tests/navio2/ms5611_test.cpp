#include "hal/navio2/ms5611.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "tests/navio2/fake_ms5611.h"

namespace flotilla::hal::navio2 {
namespace {

using testing::FakeMs5611;
using testing::kProm;

// Tests the CRC-4 against the AN520 application note's example PROM (CRC 0xB).
TEST(Ms5611Crc4, MatchesApplicationNoteExample) {
  EXPECT_EQ(ms5611_crc4({0x3132, 0x3334, 0x3536, 0x3738, 0x3940, 0x4142, 0x4344, 0x4500}), 0x0B);
}

// Tests the first-order compensation against the datasheet example: 20.07 C, 1000.09 mbar.
TEST(Ms5611Compensate, MatchesDatasheetExample) {
  const Ms5611Reading r = ms5611_compensate(kProm, 9085466, 8569150);
  EXPECT_DOUBLE_EQ(r.temperature_c, 20.07);
  EXPECT_DOUBLE_EQ(r.pressure_pa, 100009.0);
}

// Tests that below 20 C the second-order terms apply (values from the datasheet formulas by hand).
TEST(Ms5611Compensate, AppliesSecondOrderWhenCold) {
  const Ms5611Reading r = ms5611_compensate(kProm, 9085466, 8000000);
  EXPECT_DOUBLE_EQ(r.temperature_c, -0.62);
  EXPECT_DOUBLE_EQ(r.pressure_pa, 95989.0);
}

// Tests that reset sends the reset command and open then reads the 8 PROM words and keeps them.
TEST(Ms5611, OpenReadsPromAfterReset) {
  FakeMs5611 chip;
  ASSERT_TRUE(Ms5611::reset(chip).ok());
  auto baro = Ms5611::open(chip);
  ASSERT_TRUE(baro.ok()) << baro.error();
  EXPECT_EQ((baro.value())->prom(), kProm);
  ASSERT_EQ(chip.commands.size(), 9u);
  EXPECT_EQ(chip.commands[0], 0x1E);
  EXPECT_EQ(chip.commands[8], 0xAE);
}

// Tests that a PROM with a wrong CRC nibble is refused, naming both values.
TEST(Ms5611, OpenRejectsBadCrc) {
  FakeMs5611 chip;
  chip.prom[7] = 0x0007;
  auto baro = Ms5611::open(chip);
  ASSERT_FALSE(baro.ok());
  EXPECT_EQ(baro.error(), "MS5611 PROM CRC 7, computed 3");
}

// Tests that an absent chip (NACK) fails at reset, and at open naming the PROM word.
TEST(Ms5611, ResetAndOpenFailWithoutChip) {
  FakeMs5611 chip;
  chip.nack = true;
  const Status reset = Ms5611::reset(chip);
  ASSERT_FALSE(reset.ok());
  EXPECT_EQ(reset.message(), "MS5611 reset: I2C transfer to 0x77: Remote I/O error");
  auto baro = Ms5611::open(chip);
  ASSERT_FALSE(baro.ok());
  EXPECT_EQ(baro.error(), "MS5611 PROM word 0: I2C transfer to 0x77: Remote I/O error");
}

// Tests that update() runs temperature then pressure conversions, waiting the OSR time for each.
TEST(Ms5611, UpdateCyclesConversionsWithoutBlocking) {
  FakeMs5611 chip;
  auto baro = std::move(Ms5611::open(chip).value());
  chip.commands.clear();
  const uint64_t wait = ms5611_conversion_time_us(Ms5611Osr::k4096);
  EXPECT_FALSE(baro->update(0));         // starts D2 at OSR 4096
  EXPECT_FALSE(baro->update(wait - 1));  // too early: no bus traffic
  EXPECT_EQ(chip.commands, (std::vector<uint8_t>{0x58}));
  EXPECT_FALSE(baro->update(wait));       // reads D2, starts D1
  auto reading = baro->update(2 * wait);  // reads D1
  ASSERT_TRUE(reading.has_value());
  EXPECT_DOUBLE_EQ(reading->pressure_pa, 100009.0);
  EXPECT_EQ(chip.commands, (std::vector<uint8_t>{0x58, 0x00, 0x48, 0x00}));
}

// Tests that an ADC read of 0 (conversion lost) is counted and the cycle restarts.
TEST(Ms5611, ZeroAdcRestartsCycle) {
  FakeMs5611 chip;
  auto baro = std::move(Ms5611::open(chip).value());
  const uint64_t wait = ms5611_conversion_time_us(Ms5611Osr::k4096);
  EXPECT_FALSE(baro->update(0));
  chip.pending = 0;  // the conversion result is lost (e.g. a reset in between)
  EXPECT_FALSE(baro->update(wait));
  EXPECT_EQ(baro->stats().zero_adc, 1u);
  EXPECT_FALSE(baro->update(wait + 1));  // a new temperature conversion starts
  EXPECT_EQ(chip.commands.back(), 0x58);
}

// Tests that a failed transfer during the cycle is counted with its message and the cycle restarts.
TEST(Ms5611, I2cErrorIsCountedAndCycleRestarts) {
  FakeMs5611 chip;
  auto baro = std::move(Ms5611::open(chip).value());
  const uint64_t wait = ms5611_conversion_time_us(Ms5611Osr::k4096);
  EXPECT_FALSE(baro->update(0));
  chip.nack = true;
  EXPECT_FALSE(baro->update(wait));
  EXPECT_EQ(baro->stats().i2c_errors, 1u);
  EXPECT_EQ(baro->last_error(), "I2C transfer to 0x77: Remote I/O error");
  chip.nack = false;
  chip.commands.clear();
  EXPECT_FALSE(baro->update(wait + 1));
  EXPECT_EQ(chip.commands, (std::vector<uint8_t>{0x58}));
}

}  // namespace
}  // namespace flotilla::hal::navio2
