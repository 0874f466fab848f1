moos_unit_test(test_alogcompare SOURCES test_value_tolerance.cpp test_run_comparison.cpp
               test_track_deviation.cpp LIBS alog_compare LABELS unit alog)
