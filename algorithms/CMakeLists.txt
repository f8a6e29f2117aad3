# flotilla_geometry: pure geometry of the Paparazzi problem (formation slots, line of sight, assignment,
# track prediction, mission outcome, collision avoidance, station keeping). No knowledge-base dependency;
# links Eigen and libccd only.
add_library(flotilla_geometry STATIC
  ccd_intersection.cpp
  collision_avoidance.cpp
  formation_slots.cpp
  hungarian.cpp
  line_of_sight.cpp
  mission_outcome.cpp
  station_keeping.cpp
  track_predictor.cpp
)
target_include_directories(flotilla_geometry PUBLIC ${PROJECT_SOURCE_DIR})
# libccd is an implementation detail of ccd_intersection.cpp: no public header includes it.
target_link_libraries(flotilla_geometry PUBLIC Eigen3::Eigen PRIVATE ccd_lib flotilla_warnings)

# flotilla_algorithms: the MAPE-K algorithm interface, its factory and the built-in algorithms.
add_library(flotilla_algorithms STATIC
  algorithm_args.cpp
  algorithm_factory.cpp
  basic_algorithms.cpp
  circle_carrot.cpp
  fleet_view.cpp
  formation_algorithm.cpp
  photographer_algorithms.cpp
  slot_arbitration.cpp
  traffic_avoidance.cpp
)
target_include_directories(flotilla_algorithms PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_algorithms PUBLIC flotilla_kb flotilla_hal_iface flotilla_geometry PRIVATE flotilla_warnings)
