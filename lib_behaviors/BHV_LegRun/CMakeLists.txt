# The leg and its end turns, a library of their own for unit tests; track-line steering
# comes from BHV_Waypoint's waypoint_core.
add_library(leg_path STATIC LegPath.cpp)
target_include_directories(leg_path PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(leg_path PUBLIC geometry PRIVATE project_warnings)
moos_behavior(BHV_LegRun BHV_LegRun.cpp)
target_link_libraries(BHV_LegRun PRIVATE leg_path waypoint_core geometry)
