moos_unit_test(test_wildcard_match SOURCES test_wildcard_match.cpp LIBS moos_util LABELS unit)
moos_unit_test(test_mbutils SOURCES test_mbutils.cpp LIBS moos_util LABELS unit)
