flotilla_add_test(verify_sil_tests
  SOURCES scenario_test.cpp mission_scoring_test.cpp sil_e2e_test.cpp recorded_mission_video_test.cpp
    figure_test.cpp fleet_launcher_test.cpp
  LIBS flotilla_sil flotilla_test_support)
target_compile_definitions(verify_sil_tests PRIVATE FLOTILLA_PATH="$<TARGET_FILE:flotilla>"
  FLOTILLAD_PATH="$<TARGET_FILE:flotillad>"
  FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(verify_sil_tests flotilla flotillad)
