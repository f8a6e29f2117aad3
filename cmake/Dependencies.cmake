# Every third-party library comes from Debian. Cross builds find the armhf/arm64 multiarch copies of
# libsodium, build GoogleTest from Debian's source, and use a static libccd built by scripts/setup.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# libsodium: always the static archive, so flotillad stays a self-contained binary.
find_path(SODIUM_INCLUDE_DIR sodium.h REQUIRED)
find_library(SODIUM_LIBRARY NAMES libsodium.a REQUIRED)
add_library(sodium_static STATIC IMPORTED GLOBAL)
set_target_properties(sodium_static PROPERTIES IMPORTED_LOCATION ${SODIUM_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${SODIUM_INCLUDE_DIR})

# libccd: static from FLOTILLA_CCD_ROOT (ARM toolchains; the host preset, for its static flotillad), else
# Debian's shared one (sanitizer and fuzz builds).
if(FLOTILLA_CCD_ROOT)
  find_library(CCD_LIBRARY NAMES libccd.a PATHS ${FLOTILLA_CCD_ROOT}/lib NO_DEFAULT_PATH REQUIRED)
  set(CCD_INCLUDE_DIR ${FLOTILLA_CCD_ROOT}/include)
else()
  find_library(CCD_LIBRARY NAMES ccd REQUIRED)
  find_path(CCD_INCLUDE_DIR ccd/ccd.h REQUIRED)
endif()
add_library(ccd_lib UNKNOWN IMPORTED GLOBAL)
set_target_properties(ccd_lib PROPERTIES IMPORTED_LOCATION ${CCD_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${CCD_INCLUDE_DIR})
if(FLOTILLA_CCD_ROOT)
  set_property(TARGET ccd_lib PROPERTY INTERFACE_LINK_LIBRARIES m)
endif()

if(FLOTILLA_TESTS)
  if(CMAKE_CROSSCOMPILING)
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
    # googletest's own CMake defines the GTest:: aliases.
  else()
    find_package(GTest REQUIRED)
  endif()
endif()
if(FLOTILLA_BENCH)
  find_package(benchmark REQUIRED)
endif()
