# uProcessWatch and uSimCurrent as a user runs them: a MOOSDB on a free port, uSimMarineV22
# drifting on uSimCurrent's current, uProcessWatch reporting uSimCurrent's death and return.
moos_unit_test(test_procwatch_live SOURCES test_procwatch_live.cpp LIBS moos_test_support
               LABELS "integration;procwatch;simcurrent" TIMEOUT 120)
add_dependencies(test_procwatch_live MOOSDB uProcessWatch uSimCurrent uSimMarineV22)
