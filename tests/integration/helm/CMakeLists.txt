# pHelmIvP end to end: a MOOSDB on a free port, the helm on a .moos and a .bhv file, mail
# from a wire client, decisions read back from the DB.
moos_unit_test(test_phelmivp SOURCES test_phelmivp.cpp LIBS moos_test_support
               LABELS "integration;helm" TIMEOUT 120)
add_dependencies(test_phelmivp MOOSDB pHelmIvP behaviors)

# A behavior project outside this tree, configured and built against the SDK package from
# the build tree and from an install prefix, then loaded by name.
moos_unit_test(test_behavior_sdk SOURCES test_behavior_sdk.cpp LIBS helm
               LABELS "integration;helm" TIMEOUT 300 ENV "MOOSIVP_BUILD=${CMAKE_BINARY_DIR}")
add_dependencies(test_behavior_sdk ivphelm_sdk)
