# pickpos as the mission scripts run it, and against the original's documented outputs.
moos_unit_test(test_pickpos_program SOURCES test_pickpos_program.cpp LIBS moos_test_support
               LABELS "integration;pickpos" TIMEOUT 60)
add_dependencies(test_pickpos_program pickpos)
moos_unit_test(test_pickpos_samples SOURCES test_pickpos_samples.cpp LIBS moos_test_support util
               NEEDS_SHARED LABELS "integration;pickpos" TIMEOUT 60)
add_dependencies(test_pickpos_samples pickpos)
