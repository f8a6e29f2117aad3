// The MS5611 as Navio2Platform runs it (hal/navio2/barometer.h): the loop-thread state machine on a fake
// chip, and the platform's sensor values and status with and without it.
#include "hal/navio2/barometer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "hal/navio2/navio2_platform.h"
#include "tests/navio2/fake_ms5611.h"
#include "tests/navio2/fake_ublox_spi.h"
#include "tests/navio2/nav_pvt_sample.h"
#include "tests/navio2/navio2_board_test.h"

namespace flotilla::hal::navio2 {
namespace {

using testing::FakeMs5611;

// An adapter that reaches the test's chip (the Barometer owns its bus; the test keeps the chip).
class BusToChip final : public I2cBus {
 public:
  explicit BusToChip(FakeMs5611& chip) : chip_(chip) {}
  Status write_read(uint8_t address, std::span<const uint8_t> write, std::span<uint8_t> read) override {
    return chip_.write_read(address, write, read);
  }

 private:
  FakeMs5611& chip_;
};

// A board whose I2C adapter may be missing; counts the opens.
struct FakeAdapter {
  FakeMs5611 chip;
  bool present = true;
  int opens = 0;
  std::string opened;
  I2cOpener opener() {
    return [this](const std::string& device) -> Result<std::unique_ptr<I2cBus>> {
      if (!present)
        return Result<std::unique_ptr<I2cBus>>::failure("open " + device + ": No such file or directory");
      ++opens;
      opened = device;
      return std::unique_ptr<I2cBus>(std::make_unique<BusToChip>(chip));
    };
  }
};

constexpr double kTickS = 0.1;  // flotillad's default loop.hz = 10

// Tests the ISA pressure altitude: 0 m at the reference, about 110.9 m at 1000 hPa below standard pressure,
// and a QNH above the pressure gives a positive altitude.
TEST(PressureAltitude, FollowsTheIsaFormula) {
  EXPECT_DOUBLE_EQ(pressure_altitude_m(kStandardPressurePa), 0.0);
  EXPECT_NEAR(pressure_altitude_m(100000.0), 110.88, 0.01);
  EXPECT_NEAR(pressure_altitude_m(89874.6), 1000.0, 0.5);  // ISA table: 1000 m
  EXPECT_NEAR(pressure_altitude_m(100000.0, 100000.0), 0.0, 1e-9);
  EXPECT_GT(pressure_altitude_m(100009.0, 102000.0), 160.0);
}

// Tests the start-up sequence, one step per tick and no waiting: open + reset, then PROM read and the first
// temperature conversion, then pressure, then the first reading.
TEST(Barometer, ComesUpOneStepPerTickWithoutWaiting) {
  FakeAdapter board;
  Barometer baro(BarometerConfig{}, board.opener());
  baro.update(0.0);
  EXPECT_EQ(board.opened, "/dev/i2c-1");
  EXPECT_EQ(board.chip.commands, (std::vector<uint8_t>{0x1E}));
  EXPECT_FALSE(baro.current());
  baro.update(kTickS);  // PROM (8 words), then D2 started
  ASSERT_EQ(board.chip.commands.size(), 10u);
  EXPECT_EQ(board.chip.commands.back(), 0x58);
  EXPECT_TRUE(baro.problem().empty()) << baro.problem();
  baro.update(2 * kTickS);  // D2 read, D1 started
  EXPECT_FALSE(baro.current());
  baro.update(3 * kTickS);  // D1 read
  ASSERT_TRUE(baro.current());
  EXPECT_DOUBLE_EQ(baro.current()->pressure_pa, 100009.0);
  EXPECT_DOUBLE_EQ(baro.current()->temperature_c, 20.07);
  EXPECT_NEAR(baro.current()->altitude_m, pressure_altitude_m(100009.0), 1e-9);
  EXPECT_EQ(baro.stats().readings, 1u);
}

// Tests that the PROM is not read before the chip has had 2.8 ms to reload it after the reset.
TEST(Barometer, WaitsForTheResetBeforeThePromAcrossCalls) {
  FakeAdapter board;
  Barometer baro(BarometerConfig{}, board.opener());
  baro.update(1.0);
  baro.update(1.001);
  EXPECT_EQ(board.chip.commands.size(), 1u);
  baro.update(1.003);
  EXPECT_GT(board.chip.commands.size(), 1u);
}

// Tests that a missing adapter is a problem naming the device, retried every kBarometerRetryS, and that the
// chip comes up once the adapter appears.
TEST(Barometer, MissingAdapterIsRetried) {
  FakeAdapter board;
  board.present = false;
  Barometer baro(BarometerConfig{}, board.opener());
  baro.update(0.0);
  EXPECT_EQ(baro.problem(), "/dev/i2c-1: open /dev/i2c-1: No such file or directory");
  board.present = true;
  baro.update(kBarometerRetryS - kTickS);
  EXPECT_EQ(board.opens, 0) << "not before the retry interval";
  baro.update(kBarometerRetryS);
  EXPECT_EQ(board.opens, 1);
  for (double now = kBarometerRetryS + kTickS; now < kBarometerRetryS + 0.35; now += kTickS) baro.update(now);
  EXPECT_TRUE(baro.current());
}

// Tests that an absent chip (NACK) and a bad PROM are problems, not readings.
TEST(Barometer, AbsentChipOrBadPromIsAProblem) {
  FakeAdapter board;
  board.chip.nack = true;
  Barometer baro(BarometerConfig{}, board.opener());
  baro.update(0.0);
  EXPECT_EQ(baro.problem(), "/dev/i2c-1: MS5611 reset: I2C transfer to 0x77: Remote I/O error");
  board.chip.nack = false;
  board.chip.prom[7] = 0x0007;
  baro.update(kBarometerRetryS);
  baro.update(kBarometerRetryS + kTickS);
  EXPECT_EQ(baro.problem(), "/dev/i2c-1: MS5611 PROM CRC 7, computed 3");
  EXPECT_FALSE(baro.current());
  EXPECT_EQ(baro.stats().failures, 2u);
}

// Tests that a transfer failing on a running chip drops the reading at once and the chip is reset later.
TEST(Barometer, FailureDropsTheReadingAndRecovers) {
  FakeAdapter board;
  Barometer baro(BarometerConfig{}, board.opener());
  double now = 0.0;
  for (; !baro.current(); now += kTickS) baro.update(now);
  board.chip.nack = true;
  baro.update(now);
  now += kTickS;
  baro.update(now);
  EXPECT_FALSE(baro.current());
  EXPECT_EQ(baro.problem(), "/dev/i2c-1: I2C transfer to 0x77: Remote I/O error");
  board.chip.nack = false;
  const double failed_at = now;
  for (now += kTickS; now < failed_at + kBarometerRetryS + 0.55; now += kTickS) baro.update(now);
  EXPECT_TRUE(baro.current());
  EXPECT_EQ(board.opens, 2);
}

class Navio2BarometerTest : public testing::Navio2BoardTest {
 protected:
  void make() {
    auto fake = std::make_unique<testing::FakeUbloxSpi>();
    spi = fake.get();
    auto p = Navio2Platform::create(config, frame(), std::move(fake), board.opener());
    ASSERT_TRUE(p.ok()) << p.error();
    boat = std::move(p).value();
  }
  void tick(double now_s) {
    spi->queue(testing::nav_pvt_frame_at(kLat, kLon, 0.0, 1.0));
    boat->sense(now_s);
  }

  FakeAdapter board;
  testing::FakeUbloxSpi* spi = nullptr;  // owned by boat
  std::unique_ptr<Navio2Platform> boat;
};

// Tests that the platform publishes pressure, temperature and altitude (above the configured QNH) once the
// barometer reads, and is reduced sensing until then.
TEST_F(Navio2BarometerTest, SensorValuesFromTheBarometer) {
  config.baro.i2c_device = "/dev/i2c-7";
  config.baro.qnh_pa = 101000.0;
  make();
  tick(0.1);
  EXPECT_EQ(board.opened, "/dev/i2c-7");
  EXPECT_TRUE(boat->sensor_values().empty());
  EXPECT_EQ(boat->status(), kStatusOk | kStatusReducedSensing);
  for (double now = 0.2; now < 0.45; now += kTickS) tick(now);
  const std::vector<SensorValue> v = boat->sensor_values();
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].name, "baro.pressure_pa");
  EXPECT_DOUBLE_EQ(v[0].value, 100009.0);
  EXPECT_EQ(v[1].name, "baro.temperature_c");
  EXPECT_DOUBLE_EQ(v[1].value, 20.07);
  EXPECT_EQ(v[2].name, "baro.altitude_m");
  EXPECT_NEAR(v[2].value, pressure_altitude_m(100009.0, 101000.0), 1e-9);
  EXPECT_EQ(boat->status(), kStatusOk);
}

// Tests that a missing barometer is reduced sensing with nothing published, not a failure, and the boat
// still drives.
TEST_F(Navio2BarometerTest, MissingBarometerIsReducedSensingNotFailure) {
  config.baro.i2c_device = "/dev/i2c-1";
  board.present = false;
  make();
  for (double now = 0.1; now < 1.0; now += kTickS) tick(now);
  EXPECT_EQ(boat->status(), kStatusOk | kStatusReducedSensing);
  EXPECT_TRUE(boat->lost_reason().empty());
  EXPECT_TRUE(boat->sensor_values().empty());
  EXPECT_EQ(boat->move_to(Position(30.0, 0.0, 0.0), 1.0), MoveStatus::kMoving);
  ASSERT_NE(boat->barometer(), nullptr);
  EXPECT_EQ(boat->barometer()->problem(), "/dev/i2c-1: open /dev/i2c-1: No such file or directory");
}

// Tests that with no barometer configured there is nothing to miss: status OK and no sensor values.
TEST_F(Navio2BarometerTest, NoBarometerConfiguredIsNotReducedSensing) {
  make();
  tick(0.1);
  EXPECT_EQ(boat->status(), kStatusOk);
  EXPECT_EQ(boat->barometer(), nullptr);
  EXPECT_EQ(board.opens, 0);
}

// Tests that a barometer address other than 0x76/0x77 is refused by name.
TEST(Navio2ConfigTest, RejectsBarometerAddress) {
  Navio2Config c;
  c.baro.address = 0x50;
  EXPECT_EQ(validate_navio2_config(c).message(), "navio2.baro_address 80 must be 0x76 (118) or 0x77 (119)");
}

}  // namespace
}  // namespace flotilla::hal::navio2
