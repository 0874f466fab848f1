# Headless mission control as a launch script uses it: a MOOSDB on a free port, pAutoPoke,
# pMissionHash, pMissionEval and uMayFinish as child processes, their exit codes and files.
moos_unit_test(test_mission_control SOURCES test_mission_control.cpp LIBS moos_test_support
               LABELS "integration;mission" TIMEOUT 180)
add_dependencies(test_mission_control MOOSDB pAutoPoke pMissionHash pMissionEval uMayFinish)
