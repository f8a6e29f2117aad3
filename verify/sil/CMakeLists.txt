# verify/sil: scenarios, the SIL fleet launcher, the gossip monitor, mission scoring, recordings and plots.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(flotilla_sil STATIC
  fleet_launcher.cpp
  fleet_monitor.cpp
  derived_inputs.cpp
  mission_scoring.cpp
  recording.cpp
  scenario.cpp
  trajectory_plot.cpp
  trial_setup.cpp
  truth_digest.cpp
)
target_include_directories(flotilla_sil PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_sil PUBLIC flotilla_daemon flotilla_stats flotilla_geometry
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs flotilla_warnings)
