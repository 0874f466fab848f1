# Another name of the AvoidObstacle behavior (its class is in ../BHV_AvoidObstacleV24).
moos_behavior(BHV_AvoidObstacle BHV_AvoidObstacle.cpp)
target_link_libraries(BHV_AvoidObstacle PRIVATE avoid_obstacle_bhv)
