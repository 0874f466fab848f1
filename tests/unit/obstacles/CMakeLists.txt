# The obstacle pieces (src/obstacles) without MOOS.
foreach(t obstacle_file obstacle_generator obstacle_geometry point_cluster obstacle_manager
          obstacle_simulator obstacle_encounters avoidance_function)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LIBS obstacles LABELS unit obstacles)
endforeach()
