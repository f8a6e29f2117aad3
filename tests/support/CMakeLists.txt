# Helpers shared by several suites (no tests of their own).
add_library(flotilla_test_support STATIC test_files.cpp)
target_include_directories(flotilla_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_test_support PRIVATE flotilla_warnings)
