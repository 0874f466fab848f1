# uMAC driven as a user drives it: a MOOSDB on a free port, uProcessWatch posting appcasts,
# uMAC on a pseudo-terminal (PtyProcess, shared with the uXMS tests) and in a pipe.
moos_unit_test(test_umac SOURCES test_umac.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../tools/PtyProcess.cpp
               LIBS moos_test_support util LABELS "integration;umac" TIMEOUT 120)
target_include_directories(test_umac PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tools)
add_dependencies(test_umac MOOSDB uProcessWatch uMAC)
