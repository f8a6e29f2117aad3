# verify/sil: scenarios, the SIL fleet launcher, the gossip monitor, mission scoring, recordings and plots.
add_library(flotilla_sil STATIC
  fleet_launcher.cpp
  fleet_monitor.cpp
  derived_inputs.cpp
  figure_script.cpp
  mission_scoring.cpp
  outcome_file.cpp
  recording.cpp
  scenario.cpp
  trajectory_plot.cpp
  trial_setup.cpp
  truth_digest.cpp
)
target_include_directories(flotilla_sil PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_sil PUBLIC flotilla_daemon flotilla_stats flotilla_geometry
  PRIVATE flotilla_warnings)
# Figures are drawn by matplotlib (verify/plot/flotilla_figures.py, run from the source tree; the
# FLOTILLA_PLOT_SCRIPT environment variable overrides the path).
set_source_files_properties(figure_script.cpp PROPERTIES COMPILE_DEFINITIONS
  FLOTILLA_PLOT_SCRIPT_DEFAULT="${PROJECT_SOURCE_DIR}/verify/plot/flotilla_figures.py")
