moos_unit_test(test_loiter_engine SOURCES test_loiter_engine.cpp LIBS loiter_core
               LABELS unit behaviors)
# Only the Loiter plugin is needed; building just it keeps others' work out of this test.
moos_unit_test(test_bhv_loiter SOURCES test_bhv_loiter.cpp LIBS helm_test_support
               LABELS unit behaviors ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}"
               DEPENDS BHV_Loiter)
moos_unit_test(test_bhv_loiter_fixtures SOURCES test_bhv_loiter_fixtures.cpp LIBS helm_test_support
               LABELS unit behaviors NEEDS_SHARED
               ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}" DEPENDS BHV_Loiter)
