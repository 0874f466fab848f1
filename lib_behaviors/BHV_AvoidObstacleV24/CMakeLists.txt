# The AvoidObstacle behavior's class, a library of its own: BHV_AvoidObstacleV24 here and the
# other names the missions use (BHV_AvoidObstacleV21, BHV_AvoidObstacle, BHV_AvoidObstacleX,
# in their own folders) are plugins of it, and unit tests drive it directly.
add_library(avoid_obstacle_bhv STATIC AvoidObstacleBehavior.cpp)
target_include_directories(avoid_obstacle_bhv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avoid_obstacle_bhv PUBLIC helm ivpbuild obstacles PRIVATE project_warnings)

moos_behavior(BHV_AvoidObstacleV24 BHV_AvoidObstacleV24.cpp)
target_link_libraries(BHV_AvoidObstacleV24 PRIVATE avoid_obstacle_bhv)
