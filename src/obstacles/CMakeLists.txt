# The obstacle side of the stack (users guide ch. 24, 58/70, 61) without MOOS: obstacle
# specs and files, random obstacle fields (gen_obstacles), point clusters and their hulls,
# the obstacle manager (pObstacleMgr), the obstacle simulator (uFldObstacleSim), vehicle /
# obstacle encounters (uFldCollObDetect), and the AvoidObstacle behavior's objective
# function. Apps post what the engines return; the behavior builds on the function.
add_library(obstacles STATIC
  AvoidanceFunction.cpp
  GenObstaclesOptions.cpp
  ObstacleAlert.cpp
  ObstacleEncounters.cpp
  ObstacleFile.cpp
  ObstacleGenerator.cpp
  ObstacleGeometry.cpp
  ObstacleManager.cpp
  ObstacleSimulator.cpp
  ObstacleSpec.cpp
  PointCluster.cpp
  PolygonView.cpp)
target_include_directories(obstacles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(obstacles PUBLIC geometry ivpcore node_report mission_control ufield
                      moos_util PRIVATE project_warnings)
# Its Impl holds types of the file's anonymous namespace, which GCC warns about
# (-Wsubobject-linkage) once the file is included into a unity batch.
set_source_files_properties(AvoidanceFunction.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
