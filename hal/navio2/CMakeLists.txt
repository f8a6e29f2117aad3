# Navio2 (Raspberry Pi): u-blox UBX over spidev, sysfs PWM, RCIO ADC, MS5611 barometer over I2C, Platform.
add_library(flotilla_navio2 STATIC
  barometer.cpp
  i2c_bus.cpp
  ms5611.cpp
  navio2_platform.cpp
  rcio_adc.cpp
  spi_device.cpp
  sysfs_pwm.cpp
  ublox_spi.cpp
  ubx.cpp
)
target_link_libraries(flotilla_navio2 PUBLIC flotilla_hal_core Threads::Threads PRIVATE flotilla_warnings)
