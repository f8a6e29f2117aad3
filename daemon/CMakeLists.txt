# daemon/: flotillad (config, loop, algorithm selection, systemd notify) and the UDP shell + flotctl.
include(${CMAKE_CURRENT_SOURCE_DIR}/shell.cmake OPTIONAL)

add_library(flotilla_daemon STATIC
  algorithm_selector.cpp
  comm_failsafe.cpp
  config.cpp
  config_help.cpp
  config_table.cpp
  daemon.cpp
  key_value_text.cpp
  log.cpp
  lockstep_gate.cpp
  loop_timer.cpp
  startup_check.cpp
  platform_factory.cpp
  recorder.cpp
  retrying_platform.cpp
  systemd_notify.cpp
  truth_channel.cpp
)
target_include_directories(flotilla_daemon PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_daemon PUBLIC flotilla_kb flotilla_algorithms flotilla_shell flotilla_sim_hal
  flotilla_hal_core PRIVATE flotilla_platypus flotilla_navio2 flotilla_dronecan flotilla_version flotilla_warnings)

add_executable(flotillad main.cpp)
target_link_libraries(flotillad PRIVATE flotilla_daemon flotilla_version flotilla_warnings)
if(FLOTILLA_STATIC_DAEMON AND NOT CMAKE_CROSSCOMPILING)
  target_link_options(flotillad PRIVATE -static)
endif()
