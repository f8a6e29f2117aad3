flotilla_add_test(navio2_test
  SOURCES
    barometer_test.cpp
    ms5611_test.cpp
    navio2_gps_uart_test.cpp
    navio2_platform_test.cpp
    navio2_reopen_test.cpp
    rcio_adc_test.cpp
    sysfs_pwm_test.cpp
    ublox_serial_test.cpp
    ublox_spi_test.cpp
    ubx_test.cpp
  LIBS flotilla_navio2 flotilla_test_support)
