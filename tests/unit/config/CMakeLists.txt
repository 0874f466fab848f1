moos_unit_test(test_mission_file SOURCES test_mission_file.cpp LIBS moos_config LABELS unit)
moos_unit_test(test_nsplug SOURCES test_nsplug.cpp LIBS moos_config LABELS unit)
moos_unit_test(test_macro_table SOURCES test_macro_table.cpp LIBS moos_config LABELS unit)
moos_unit_test(test_nsplug_condition SOURCES test_nsplug_condition.cpp LIBS moos_config
  LABELS unit)
