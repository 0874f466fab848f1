# Another name of the AvoidObstacle behavior (its class is in ../BHV_AvoidObstacleV24).
moos_behavior(BHV_AvoidObstacleV21 BHV_AvoidObstacleV21.cpp)
target_link_libraries(BHV_AvoidObstacleV21 PRIVATE avoid_obstacle_bhv)
