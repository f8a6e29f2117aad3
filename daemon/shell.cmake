# The UDP shell and flotctl, included from daemon/CMakeLists.txt (docs/SHELL.md).
add_library(flotilla_shell STATIC
  ${CMAKE_CURRENT_LIST_DIR}/request_mac.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shell_commands.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shell_server.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shell_source_limit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flotctl_client.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flotctl_cli.cpp
)
target_include_directories(flotilla_shell PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_shell PUBLIC flotilla_kb sodium_static Threads::Threads PRIVATE flotilla_warnings)

add_executable(flotctl ${CMAKE_CURRENT_LIST_DIR}/flotctl.cpp)
target_link_libraries(flotctl PRIVATE flotilla_shell flotilla_warnings)
