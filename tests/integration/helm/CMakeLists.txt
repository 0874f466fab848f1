# pHelmIvP end to end: a MOOSDB on a free port, the helm on a .moos and a .bhv file, mail
# from a wire client, decisions read back from the DB.
moos_unit_test(test_phelmivp SOURCES test_phelmivp.cpp LIBS moos_test_support ivpcore
               LABELS "integration;helm" TIMEOUT 120)
add_dependencies(test_phelmivp MOOSDB pHelmIvP behaviors)
# The same on the fixture missions of ../shared.
moos_unit_test(test_phelmivp_fixtures SOURCES test_phelmivp_fixtures.cpp LIBS moos_test_support
               LABELS "integration;helm" TIMEOUT 120 NEEDS_SHARED)
add_dependencies(test_phelmivp_fixtures MOOSDB pHelmIvP behaviors)

# A behavior project outside this tree, configured and built against the SDK package from
# the build tree and from an install prefix, then loaded by name.
moos_unit_test(test_behavior_sdk SOURCES test_behavior_sdk.cpp LIBS helm moos_test_support
               LABELS "integration;helm" TIMEOUT 300 ENV "MOOSIVP_BUILD=${CMAKE_BINARY_DIR}")
add_dependencies(test_behavior_sdk ivphelm_sdk)

# The guide's SimpleWaypoint example (ch. 13, simple_waypoint/) built out of tree against
# the build tree's SDK and run by a helm on alder.bhv with scripted navigation.
moos_unit_test(test_simple_waypoint_sdk SOURCES test_simple_waypoint_sdk.cpp LIBS helm
               moos_test_support
               LABELS "integration;helm" TIMEOUT 120 ENV "MOOSIVP_BUILD=${CMAKE_BINARY_DIR}")
add_dependencies(test_simple_waypoint_sdk ivphelm_sdk)
