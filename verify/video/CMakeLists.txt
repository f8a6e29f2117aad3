# Video validation: synthetic overhead renderer and the coverage analyzer (docs/VIDEO.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

add_library(flotilla_video STATIC
  boat_painter.cpp
  camera.cpp
  geometry.cpp
  glint_field.cpp
  option_values.cpp
  recording.cpp
  renderer.cpp
  truth_file.cpp
  water_texture.cpp
  annotation.cpp
  boat_segmenter.cpp
  hull_appearance.cpp
  hull_length.cpp
  water_model.cpp
  coverage_analyzer.cpp
  identity_tracker.cpp
  marker_palette.cpp
  scale_estimator.cpp
  video_cli.cpp
)
target_include_directories(flotilla_video PUBLIC ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(flotilla_video PUBLIC flotilla_geometry opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio
  PRIVATE flotilla_warnings)
