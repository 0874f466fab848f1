moos_unit_test(test_stationkeep_core SOURCES test_stationkeep_core.cpp LIBS stationkeep_core
               LABELS unit)
moos_unit_test(test_stationkeep_behavior SOURCES test_stationkeep_behavior.cpp LIBS helm_test_support
               LABELS unit ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}"
               DEPENDS BHV_StationKeep BHV_ConstantHeading)
moos_unit_test(test_stationkeep_fixtures SOURCES test_stationkeep_fixtures.cpp
               LIBS helm_test_support LABELS unit NEEDS_SHARED
               ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}" DEPENDS BHV_StationKeep)
