# Campaign files, decisions and attribution (no processes), then end-to-end runs of `flotilla verify` and
# `flotilla merge` on tiny-guard.conf (a few seconds each).
flotilla_add_test(verify_campaign_test
  SOURCES campaign_files_test.cpp campaign_decision_test.cpp danger_score_test.cpp resume_check_test.cpp
  LIBS flotilla_campaign flotilla_test_support)

flotilla_add_test(verify_campaign_statsmodels_test
  SOURCES attribute_statsmodels_test.cpp ../verify_stats/python_runner.cpp
  LIBS flotilla_campaign flotilla_test_support)
target_compile_definitions(verify_campaign_statsmodels_test PRIVATE FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

flotilla_add_test(verify_campaign_e2e_test
  SOURCES campaign_e2e_test.cpp
  LIBS flotilla_campaign flotilla_test_support)
target_compile_definitions(verify_campaign_e2e_test PRIVATE FLOTILLA_PATH="$<TARGET_FILE:flotilla>"
  FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(verify_campaign_e2e_test flotilla flotillad)
