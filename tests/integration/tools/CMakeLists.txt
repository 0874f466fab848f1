# The scoping tools driven as a user drives them: a MOOSDB on a free port, uPokeDB and uXMS
# as child processes (uXMS also through a pseudo-terminal).
moos_unit_test(test_upokedb SOURCES test_upokedb.cpp LIBS moos_test_support
               LABELS "integration;tools" TIMEOUT 120)
add_dependencies(test_upokedb MOOSDB uPokeDB)
moos_unit_test(test_uxms SOURCES test_uxms.cpp PtyProcess.cpp LIBS moos_test_support util
               LABELS "integration;tools" TIMEOUT 180)
add_dependencies(test_uxms MOOSDB uPokeDB uXMS)
