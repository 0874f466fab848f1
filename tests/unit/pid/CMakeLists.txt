moos_unit_test(test_scalar_pid SOURCES test_scalar_pid.cpp LIBS marine_pid LABELS unit pid)
moos_unit_test(test_marine_pid_controller SOURCES test_marine_pid_controller.cpp LIBS marine_pid
               LABELS unit pid)
