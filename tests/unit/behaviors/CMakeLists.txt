moos_unit_test(test_builtin_behaviors SOURCES test_builtin_behaviors.cpp LIBS helm_test_support
               LABELS unit ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}" DEPENDS behaviors)
moos_unit_test(test_waypoint_engine SOURCES test_waypoint_engine.cpp
               LIBS waypoint_core helm_test_support LABELS unit
               ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}" DEPENDS BHV_Waypoint)
moos_unit_test(test_helm_guide_listings SOURCES test_helm_guide_listings.cpp LIBS helm
               LABELS unit NEEDS_SHARED ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}"
               DEPENDS behaviors)
moos_unit_test(test_behavior_fixtures SOURCES test_behavior_fixtures.cpp LIBS helm_test_support
               LABELS unit NEEDS_SHARED ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}"
               DEPENDS behaviors)
