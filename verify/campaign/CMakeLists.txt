# verify/campaign: statistical model-checking campaigns (run, resume, shard, merge), input attribution and
# the Markdown report with its figures.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(flotilla_campaign STATIC
  atomic_write.cpp
  attribution.cpp
  campaign_params.cpp
  campaign_report.cpp
  campaign_rule.cpp
  campaign_runner.cpp
  resume_check.cpp
  campaign_summary.cpp
  campaign_tracker.cpp
  chart_png.cpp
  cross_entropy_stage.cpp
  danger_score.cpp
  progress_line.cpp
  shard_merge.cpp
  trial_record.cpp
  trial_runner.cpp
)
target_include_directories(flotilla_campaign PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_campaign PUBLIC flotilla_sil flotilla_stats Threads::Threads
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs flotilla_warnings)
