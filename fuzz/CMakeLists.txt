# libFuzzer targets (clang only: the `fuzz` preset), one per parser that takes outside bytes. scripts/test
# runs each for a bounded time over its seed corpus in fuzz/corpus/<target>/ (docs/FUZZING.md).
add_custom_target(fuzzers)
function(flotilla_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(fuzzers ${name})
endfunction()

# Knowledge base and gossip (kb/).
flotilla_add_fuzzer(fuzz_kb_decode fuzz_kb_decode.cpp)
target_link_libraries(fuzz_kb_decode PRIVATE flotilla_kb)

flotilla_add_fuzzer(fuzz_gossip_receive fuzz_gossip_receive.cpp)
target_link_libraries(fuzz_gossip_receive PRIVATE flotilla_kb)

flotilla_add_fuzzer(fuzz_value_text fuzz_value_text.cpp)
target_link_libraries(fuzz_value_text PRIVATE flotilla_kb flotilla_warnings)

# The UDP shell and the daemon's config (daemon/).
flotilla_add_fuzzer(fuzz_shell_request fuzz_shell_request.cpp)
target_link_libraries(fuzz_shell_request PRIVATE flotilla_shell flotilla_warnings)

flotilla_add_fuzzer(fuzz_config fuzz_config.cpp)
target_link_libraries(fuzz_config PRIVATE flotilla_daemon flotilla_warnings)

flotilla_add_fuzzer(fuzz_config_value fuzz_config_value.cpp)
target_link_libraries(fuzz_config_value PRIVATE flotilla_daemon flotilla_hal_core flotilla_warnings)

# Verification inputs (verify/). The fuzz preset builds no host tools (they need OpenCV), so the parsers'
# own sources, which do not, are compiled in directly.
flotilla_add_fuzzer(fuzz_scenario fuzz_scenario.cpp ${PROJECT_SOURCE_DIR}/verify/sil/scenario.cpp
  ${PROJECT_SOURCE_DIR}/verify/sil/derived_inputs.cpp
  ${PROJECT_SOURCE_DIR}/verify/stats/input_spec.cpp ${PROJECT_SOURCE_DIR}/verify/stats/counter_rng.cpp)
target_link_libraries(fuzz_scenario PRIVATE flotilla_daemon flotilla_warnings)

flotilla_add_fuzzer(fuzz_trials_csv fuzz_trials_csv.cpp ${PROJECT_SOURCE_DIR}/verify/campaign/trial_record.cpp
  ${PROJECT_SOURCE_DIR}/verify/campaign/atomic_write.cpp)
target_link_libraries(fuzz_trials_csv PRIVATE flotilla_kb flotilla_hal_core flotilla_warnings)

# Hardware protocols (hal/).
flotilla_add_fuzzer(fuzz_ubx fuzz_ubx.cpp)
target_link_libraries(fuzz_ubx PRIVATE flotilla_navio2 flotilla_warnings)

flotilla_add_fuzzer(fuzz_nmea fuzz_nmea.cpp)
target_link_libraries(fuzz_nmea PRIVATE flotilla_platypus flotilla_warnings)

flotilla_add_fuzzer(fuzz_lutra fuzz_lutra.cpp)
target_link_libraries(fuzz_lutra PRIVATE flotilla_platypus flotilla_warnings)

flotilla_add_fuzzer(fuzz_dronecan_reassembler fuzz_dronecan_reassembler.cpp)
target_link_libraries(fuzz_dronecan_reassembler PRIVATE flotilla_dronecan flotilla_warnings)

flotilla_add_fuzzer(fuzz_dronecan_messages fuzz_dronecan_messages.cpp)
target_link_libraries(fuzz_dronecan_messages PRIVATE flotilla_dronecan flotilla_warnings)
