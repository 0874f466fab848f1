moos_unit_test(test_mission_file SOURCES test_mission_file.cpp LIBS moos_config LABELS unit)
moos_unit_test(test_nsplug SOURCES test_nsplug.cpp LIBS moos_config LABELS unit)
