# BHV_MaxDepth and BHV_PeriodicSurface: their parts, then the plugins in a helm.
moos_unit_test(test_surface_cycle SOURCES test_surface_cycle.cpp LIBS periodic_surface_core
               LABELS unit)
moos_unit_test(test_mark_watcher SOURCES test_mark_watcher.cpp LIBS periodic_surface_core
               LABELS unit)
# ivptest::at(), the ivpbuild tests' point evaluation, from tests/unit/ivpbuild.
moos_unit_test(test_depth_limit_function SOURCES test_depth_limit_function.cpp LIBS depth_limit
               INCLUDES ${CMAKE_SOURCE_DIR}/tests/unit/ivpbuild LABELS unit)
moos_unit_test(test_depth_behaviors_helm SOURCES test_depth_behaviors_helm.cpp LIBS helm_test_support
               LABELS unit ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}"
               DEPENDS BHV_MaxDepth BHV_PeriodicSurface BHV_ConstantDepth BHV_ConstantSpeed)
moos_unit_test(test_depth_behaviors_fixtures SOURCES test_depth_behaviors_fixtures.cpp
               LIBS helm_test_support LABELS unit NEEDS_SHARED
               ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}"
               DEPENDS BHV_MaxDepth BHV_PeriodicSurface BHV_ConstantDepth BHV_ConstantSpeed)
