# Obstacle benchmarks: pObstacleMgr under 2,000 sensed points a second on 50 obstacles (its
# engine, and the app with a real MOOSDB), and the helm with 20 spawned AvoidObstacle
# behaviors. A plain program printing key=value lines; a short smoke run keeps it working.
add_executable(bench_obstacles bench_obstacles.cpp)
target_link_libraries(bench_obstacles PRIVATE obstacles helm moos_test_support project_warnings)
add_dependencies(bench_obstacles MOOSDB pObstacleMgr BHV_AvoidObstacleV24 BHV_Waypoint)
moos_add_test(bench_obstacles_quick COMMAND bench_obstacles --quick TIMEOUT 120
              LABELS bench obstacles)
