flotilla_add_test(platypus_test
  SOURCES
    line_splitter_test.cpp
    lutra_codec_test.cpp
    lutra_link_test.cpp
    lutra_telemetry_test.cpp
    nmea_test.cpp
    platypus_platform_test.cpp
    serial_port_test.cpp
  LIBS flotilla_platypus flotilla_test_support)
# Issue 9: the same waypoint mission on hal=sim and on the Platypus backend against a pty board emulator.
flotilla_add_test(platypus_sil_vs_hardware_test
  SOURCES sil_vs_hardware_test.cpp
  LIBS flotilla_platypus flotilla_sim_hal flotilla_algorithms flotilla_kb)
