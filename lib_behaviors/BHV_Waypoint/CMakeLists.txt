# The waypoint sequencing and track-line geometry, a library of their own for unit tests.
add_library(waypoint_core STATIC WaypointEngine.cpp TrackLine.cpp LegEfficiency.cpp)
target_include_directories(waypoint_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waypoint_core PUBLIC geometry PRIVATE project_warnings)
moos_behavior(BHV_Waypoint BHV_Waypoint.cpp)
target_link_libraries(BHV_Waypoint PRIVATE waypoint_core geometry)
