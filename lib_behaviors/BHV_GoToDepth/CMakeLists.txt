# The depth schedule (levels, capture, hold times, repeats) is a library of its own for
# unit tests.
add_library(depth_schedule STATIC DepthSchedule.cpp)
target_include_directories(depth_schedule PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(depth_schedule PUBLIC moos_util PRIVATE project_warnings)
moos_behavior(BHV_GoToDepth BHV_GoToDepth.cpp)
target_link_libraries(BHV_GoToDepth PRIVATE depth_schedule)
