# The behaviors of issue 12's single-vehicle side (and those the guide only names): their
# parts, then the plugins in a helm.
set(MORE_BEHAVIORS BHV_BearingLine BHV_TestFailure BHV_PeriodicSpeed BHV_GoToDepth
    BHV_MemoryTurnLimit BHV_MaxSpeed BHV_HSLine BHV_FixedTurn BHV_ZigZag BHV_LegRun
    BHV_OpRegionV24 BHV_ConstantSpeed BHV_ConstantHeading)
moos_unit_test(test_more_behaviors
               SOURCES test_bearing_line.cpp test_test_failure.cpp test_periodic_speed.cpp
                       test_gotodepth.cpp test_memory_turn_limit.cpp test_max_speed.cpp
                       test_hsline.cpp test_fixed_turn.cpp test_zigzag.cpp test_legrun.cpp
                       test_opregion.cpp
               LIBS helm_test_support depth_schedule heading_history fixed_turn_core leg_path
                    opregion_core
               LABELS unit ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}"
               # ivptest::at(), the ivpbuild tests' point evaluation.
               INCLUDES ${CMAKE_SOURCE_DIR}/tests/unit/ivpbuild DEPENDS ${MORE_BEHAVIORS})
