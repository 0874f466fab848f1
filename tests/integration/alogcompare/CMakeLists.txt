# alogcompare as a user runs it: on logs of our own making, and on two runs of the original.
moos_unit_test(test_alogcompare_cli SOURCES test_alogcompare_cli.cpp LABELS integration alog)
target_include_directories(test_alogcompare_cli PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/alog)
add_dependencies(test_alogcompare_cli alogcompare)
moos_unit_test(test_alogcompare_originals SOURCES test_alogcompare_originals.cpp
               LABELS integration alog NEEDS_SHARED)
target_include_directories(test_alogcompare_originals PRIVATE
                           ${CMAKE_SOURCE_DIR}/tests/integration/alog)
add_dependencies(test_alogcompare_originals alogcompare)
