# alogview's replay (src/alogview) on logs the tests write, and on the original's Alpha log.
moos_unit_test(test_alogview_replay SOURCES test_alogview_replay.cpp LIBS alogview_lib
               LABELS unit alogview)
moos_unit_test(test_alogview_fixture SOURCES test_alogview_fixture.cpp LIBS alogview_lib
               NEEDS_SHARED LABELS unit alogview)
