# The vehicle loop as a user runs it: a MOOSDB on a free port, uSimMarineV22 and
# pMarinePIDV22 and pNodeReporter as child processes, the helm's decisions poked over the wire.
moos_unit_test(test_sim_pid_loop SOURCES test_sim_pid_loop.cpp LIBS moos_test_support
               LABELS "integration;vehicle" TIMEOUT 120)
add_dependencies(test_sim_pid_loop MOOSDB uSimMarineV22 uSimMarine pMarinePIDV22 pMarinePID
                 pNodeReporter)
