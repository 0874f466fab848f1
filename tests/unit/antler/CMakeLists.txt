moos_unit_test(test_run_line SOURCES test_run_line.cpp LIBS antler LABELS unit)
moos_unit_test(test_antler_config SOURCES test_antler_config.cpp LIBS antler LABELS unit)
moos_unit_test(test_antler_fixtures SOURCES test_antler_fixtures.cpp LIBS antler NEEDS_SHARED
  LABELS unit)
moos_unit_test(test_child_command SOURCES test_child_command.cpp LIBS antler LABELS unit)
moos_unit_test(test_mission_overloads SOURCES test_mission_overloads.cpp LIBS antler LABELS unit)
moos_unit_test(test_antler_command_line SOURCES test_antler_command_line.cpp LIBS antler
  LABELS unit)
moos_unit_test(test_program_locator SOURCES test_program_locator.cpp LIBS antler LABELS unit)
moos_unit_test(test_distributed_antler SOURCES test_distributed_antler.cpp LIBS antler
  LABELS unit)
