# Another name of the AvoidObstacle behavior (its class is in ../BHV_AvoidObstacleV24).
moos_behavior(BHV_AvoidObstacleX BHV_AvoidObstacleX.cpp)
target_link_libraries(BHV_AvoidObstacleX PRIVATE avoid_obstacle_bhv)
