moos_unit_test(test_moos_geodesy SOURCES test_moos_geodesy.cpp LIBS geodesy LABELS unit geodesy)
