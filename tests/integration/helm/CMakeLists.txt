# pHelmIvP end to end: a MOOSDB on a free port, the helm on a .moos and a .bhv file, mail
# from a wire client, decisions read back from the DB.
moos_unit_test(test_phelmivp SOURCES test_phelmivp.cpp LIBS moos_test_support
               LABELS "integration;helm" TIMEOUT 120)
add_dependencies(test_phelmivp MOOSDB pHelmIvP behaviors)
