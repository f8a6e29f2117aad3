// Navio2BoardTest: the fixture the Navio2 board suites share, a sysfs-shaped temporary tree and a config
// pointing at it: pwmchip0 with channels 0 and 1 exported, and an RCIO ADC tree beside it. No barometer.
#pragma once

#include <string>

#include "hal/navio2/navio2_platform.h"
#include "tests/navio2/temp_tree.h"
#include "tests/support/board_test.h"

namespace flotilla::hal::navio2::testing {

// The origin is where the fake receiver's NAV-PVT fixes are: nav_pvt_frame_at(kLat, kLon, ...).
class Navio2BoardTest : public flotilla::testing::BoardTest<47.6123456, -122.3456789> {
 protected:
  Navio2BoardTest() {
    shape_pwm_chip();
    t.write("adc/ch2", "1000\n");
    t.write("adc/ch3", "0\n");
    config.pwm_root = t.root() / "pwmchip0";
    config.adc_root = t.root() / "adc";
    config.baro.i2c_device.clear();  // no barometer unless a test gives one (tests/navio2/fake_ms5611.h)
  }

  /// A pwmchip0 with channels 0 and 1 as the kernel leaves them after export: disabled, zero period and duty.
  void shape_pwm_chip() const {
    t.write("pwmchip0/export", "");
    for (const char* ch : {"pwm0/", "pwm1/"}) {
      for (const char* f : {"period", "duty_cycle", "enable"})
        t.write(std::string("pwmchip0/") + ch + f, "0\n");
    }
  }
  /// The text of channel `ch`'s sysfs attribute `attr` ("period", "duty_cycle", "enable").
  std::string pwm(int ch, const char* attr) const {
    return t.read("pwmchip0/pwm" + std::to_string(ch) + "/" + attr);
  }

  TempTree t;
  Navio2Config config;
};

}  // namespace flotilla::hal::navio2::testing
