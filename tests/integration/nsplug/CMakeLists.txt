moos_unit_test(test_nsplug_program SOURCES test_nsplug_program.cpp LIBS moos_test_support
               LABELS "integration;nsplug" TIMEOUT 60)
add_dependencies(test_nsplug_program nsplug)
