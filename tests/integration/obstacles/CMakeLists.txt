# The obstacle apps as a mission runs them: a real MOOSDB on a free port, the apps as
# processes, gen_obstacles' file read by uFldObstacleSim.
moos_unit_test(test_obstacle_apps_live SOURCES test_obstacle_apps_live.cpp
               LIBS moos_test_support obstacles LABELS "integration;obstacles" TIMEOUT 90)
add_dependencies(test_obstacle_apps_live MOOSDB uFldObstacleSim pObstacleMgr uFldCollObDetect
                 gen_obstacles)
