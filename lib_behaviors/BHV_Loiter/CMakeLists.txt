# The orbit logic (vertex choice, direction, acquire modes), a library of its own for unit
# tests; vertex arrival comes from BHV_Waypoint's waypoint_core.
add_library(loiter_core STATIC LoiterEngine.cpp)
target_include_directories(loiter_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loiter_core PUBLIC waypoint_core geometry PRIVATE project_warnings)
moos_behavior(BHV_Loiter BHV_Loiter.cpp)
target_link_libraries(BHV_Loiter PRIVATE loiter_core geometry)
