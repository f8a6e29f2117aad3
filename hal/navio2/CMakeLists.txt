# Navio2 (Raspberry Pi): u-blox UBX over spidev or a UART, sysfs PWM, RCIO ADC, MS5611 barometer over I2C, Platform.
add_library(flotilla_navio2 STATIC
  barometer.cpp
  i2c_bus.cpp
  ms5611.cpp
  navio2_platform.cpp
  rcio_adc.cpp
  spi_device.cpp
  sysfs_pwm.cpp
  ublox_serial.cpp
  ublox_spi.cpp
  ubx.cpp
)
# flotilla_platypus for its raw non-blocking tty (SerialPort), which UbloxSerial reads (navio2.gps=uart).
target_link_libraries(flotilla_navio2 PUBLIC flotilla_hal_core flotilla_platypus Threads::Threads
                      PRIVATE flotilla_warnings)
