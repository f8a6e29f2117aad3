# tests/shell: value text, request MACs, the shell server (in-process and over UDP) and flotctl.
if(NOT TARGET flotilla_shell)
  return()
endif()
flotilla_add_test(shell_tests
  SOURCES value_text_test.cpp request_mac_test.cpp shell_rate_limit_test.cpp shell_source_limit_test.cpp shell_execute_test.cpp
          shell_udp_test.cpp flotctl_test.cpp flotctl_options_test.cpp shell_del_test.cpp shell_test_support.cpp
  LIBS flotilla_shell flotilla_version flotilla_test_support)
add_dependencies(shell_tests flotctl)
# flotctl runs as a subprocess; cross builds start it under the same emulator as the test itself.
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " _flotctl_emulator)
target_compile_definitions(shell_tests PRIVATE FLOTCTL_PATH="$<TARGET_FILE:flotctl>"
                                               FLOTCTL_EMULATOR="${_flotctl_emulator}")
