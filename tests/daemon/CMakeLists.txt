flotilla_add_test(daemon_tests
  SOURCES config_test.cpp config_doc_test.cpp loop_timer_test.cpp lockstep_gate_test.cpp algorithm_selector_test.cpp
    log_test.cpp
    hardware_wiring_test.cpp truth_channel_test.cpp
  LIBS flotilla_daemon)
target_compile_definitions(daemon_tests PRIVATE FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# End-to-end: real flotillad processes on loopback.
flotilla_add_test(daemon_e2e_tests
  SOURCES daemon_e2e_test.cpp daemon_cli_test.cpp systemd_notify_test.cpp process.cpp
  LIBS flotilla_kb flotilla_version flotilla_test_support)
target_compile_definitions(daemon_e2e_tests PRIVATE FLOTILLAD_PATH="$<TARGET_FILE:flotillad>"
  FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLOTILLA_EMULATOR="${CMAKE_CROSSCOMPILING_EMULATOR}")
add_dependencies(daemon_e2e_tests flotillad)
