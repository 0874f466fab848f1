# Plugins for the loader tests, built exactly as third-party behaviors are.
set(TEST_BEHAVIOR_DIR ${CMAKE_BINARY_DIR}/tests/behaviors)
foreach(bhv BHV_TestPlugin BHV_NoFactory)
  add_library(${bhv} MODULE plugins/${bhv}.cpp)
  target_link_libraries(${bhv} PRIVATE helm project_warnings)
  set_target_properties(${bhv} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TEST_BEHAVIOR_DIR})
endforeach()

moos_unit_test(test_behavior_file SOURCES test_behavior_file.cpp LIBS helm LABELS unit)
moos_unit_test(test_mode_set SOURCES test_mode_set.cpp LIBS helm LABELS unit)
# The .bhv reader and the mode sets on the fixture missions of ../shared.
moos_unit_test(test_behavior_file_fixtures SOURCES test_behavior_file_fixtures.cpp LIBS helm
               LABELS unit NEEDS_SHARED)
moos_unit_test(test_mode_set_fixtures SOURCES test_mode_set_fixtures.cpp LIBS helm
               LABELS unit NEEDS_SHARED)
moos_unit_test(test_info_buffer SOURCES test_info_buffer.cpp LIBS helm LABELS unit)
moos_unit_test(test_helm_engine SOURCES test_helm_engine.cpp LIBS helm LABELS unit)
moos_unit_test(test_behavior_loader SOURCES test_behavior_loader.cpp LIBS helm LABELS unit
               ENV "TEST_BEHAVIOR_DIR=${TEST_BEHAVIOR_DIR}" DEPENDS BHV_TestPlugin BHV_NoFactory)
moos_unit_test(test_visual_hints SOURCES test_visual_hints.cpp LIBS helm LABELS unit)
moos_unit_test(test_helm_report SOURCES test_helm_report.cpp LIBS helm LABELS unit)
# The helm's strings against the original's samples in ../shared/spec/original-samples.
moos_unit_test(test_helm_original_samples SOURCES test_helm_original_samples.cpp LIBS helm
               LABELS unit NEEDS_SHARED)
