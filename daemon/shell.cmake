# The UDP shell and flotctl, included from daemon/CMakeLists.txt (docs/SHELL.md).
add_library(flotilla_shell STATIC
  ${CMAKE_CURRENT_LIST_DIR}/request_mac.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shell_commands.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shell_server.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shell_source_limit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flotctl_client.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flotctl_cli.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flotctl_options.cpp
)
target_include_directories(flotilla_shell PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_shell PUBLIC flotilla_kb sodium_static Threads::Threads
  PRIVATE flotilla_version flotilla_warnings)
# Static glibc cannot look host names up (getaddrinfo needs the NSS modules of the glibc it was built with).
if(CMAKE_EXE_LINKER_FLAGS MATCHES "(^| )-static( |$)")
  target_compile_definitions(flotilla_shell PRIVATE FLOTILLA_NUMERIC_HOSTS_ONLY)
endif()

add_executable(flotctl ${CMAKE_CURRENT_LIST_DIR}/flotctl.cpp)
target_link_libraries(flotctl PRIVATE flotilla_shell flotilla_warnings)
# Line editing and history at flotctl's prompt: libedit (readline API) where pkg-config finds it, which is
# the host build; the static ARM builds have none and keep the plain prompt.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(LIBEDIT QUIET IMPORTED_TARGET libedit)
  endif()
endif()
if(TARGET PkgConfig::LIBEDIT)
  target_link_libraries(flotctl PRIVATE PkgConfig::LIBEDIT)
  target_compile_definitions(flotctl PRIVATE FLOTILLA_HAVE_LIBEDIT)
  message(STATUS "flotctl: line editing with libedit ${LIBEDIT_VERSION}")
else()
  message(STATUS "flotctl: no libedit, plain prompt")
endif()
