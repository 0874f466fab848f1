# The depth-ceiling function is a library of its own: unit-tested, and shared with
# BHV_PeriodicSurface, whose surfacing preference is a ceiling at depth 0.
add_library(depth_limit STATIC DepthLimitFunction.cpp)
target_include_directories(depth_limit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(depth_limit PUBLIC ivpbuild PRIVATE project_warnings)
moos_behavior(BHV_MaxDepth BHV_MaxDepth.cpp)
target_link_libraries(BHV_MaxDepth PRIVATE depth_limit)
