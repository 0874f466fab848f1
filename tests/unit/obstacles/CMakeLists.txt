# The obstacle pieces (src/obstacles) without MOOS.
foreach(t obstacle_file obstacle_generator obstacle_geometry point_cluster obstacle_manager
          obstacle_simulator obstacle_encounters avoidance_function)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LIBS obstacles LABELS unit obstacles)
endforeach()
# The AvoidObstacle behavior, as a class and through the helm with this build's plugins.
moos_unit_test(test_avoid_obstacle_behavior SOURCES test_avoid_obstacle_behavior.cpp
               LIBS avoid_obstacle_bhv helm_test_support marine_sim marine_pid LABELS unit obstacles
               ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}" DEPENDS behaviors)
# The apps through InProcessComms, with the Bo-Alpha mission's blocks.
moos_unit_test(test_obstacle_apps SOURCES test_obstacle_apps.cpp
               LIBS pobstaclemgr_app ufldobstaclesim_app ufldcollobdetect_app
               LABELS unit obstacles)
