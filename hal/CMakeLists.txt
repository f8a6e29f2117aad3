# hal/: the Platform interface, frames, shared guidance, and the real-hardware backends in subfolders.
add_library(flotilla_hal_iface INTERFACE)
target_include_directories(flotilla_hal_iface INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_hal_iface INTERFACE Eigen3::Eigen)

# Frames (WGS84/ECEF/ENU), guidance controllers, the Null backend and the reopening wrapper: no device I/O.
add_library(flotilla_hal_core STATIC
  geodesy.cpp
  guided_drive.cpp
  holonomic_guidance.cpp
  null_platform.cpp
  number_text.cpp
  pid.cpp
  reopening_platform.cpp
  surface_guidance.cpp
)
target_link_libraries(flotilla_hal_core PUBLIC flotilla_hal_iface PRIVATE flotilla_warnings)

foreach(sub platypus navio2 dronecan)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
