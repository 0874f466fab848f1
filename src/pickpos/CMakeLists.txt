# pickpos's logic: the fixed name and color lists, the command line, the picks.
add_library(pickpos_lib STATIC FleetLists.cpp PickPosOptions.cpp PickPos.cpp)
target_include_directories(pickpos_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pickpos_lib PUBLIC moos_util PRIVATE geometry project_warnings)
