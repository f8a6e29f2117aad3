# verify/campaign: statistical model-checking campaigns (run, resume, shard, merge), input attribution and
# the Markdown report with its figures.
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
  cross_entropy_stage.cpp
  danger_score.cpp
  directory_lock.cpp
  progress_line.cpp
  shard_merge.cpp
  trial_record.cpp
  trial_runner.cpp
)
target_include_directories(flotilla_campaign PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_campaign PUBLIC flotilla_sil flotilla_stats Threads::Threads
  PRIVATE flotilla_warnings)
