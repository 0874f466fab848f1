# The station-keep logic (speed ramp, passive mode, station point), a library of its own
# for unit tests.
add_library(stationkeep_core STATIC StationKeepSpeed.cpp PassiveStationKeep.cpp StationPoint.cpp)
target_include_directories(stationkeep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stationkeep_core PRIVATE project_warnings)
moos_behavior(BHV_StationKeep BHV_StationKeep.cpp)
target_link_libraries(BHV_StationKeep PRIVATE stationkeep_core geometry)
