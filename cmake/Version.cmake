# One generated header carries the project's version to every program: #include "flotilla/version.h".
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.h.in ${CMAKE_BINARY_DIR}/generated/flotilla/version.h @ONLY)
add_library(flotilla_version INTERFACE)
target_include_directories(flotilla_version INTERFACE ${CMAKE_BINARY_DIR}/generated)
