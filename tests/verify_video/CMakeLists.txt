flotilla_add_test(verify_video_test
  SOURCES
    boat_segmenter_test.cpp
    coverage_analyzer_test.cpp
    geometry_test.cpp
    hull_length_test.cpp
    identity_tracker_test.cpp
    marker_palette_test.cpp
    marker_tracking_test.cpp
    option_values_test.cpp
    recording_test.cpp
    renderer_test.cpp
    scale_estimator_test.cpp
    video_cli_test.cpp
  LIBS flotilla_video)
