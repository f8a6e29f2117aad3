# Helpers shared by several suites (no tests of their own). test_frame.h is header-only (it needs hal, which
# the board suites link anyway).
add_library(flotilla_test_support STATIC test_files.cpp scoped_temp_dir.cpp)
target_include_directories(flotilla_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_test_support PRIVATE flotilla_warnings)
