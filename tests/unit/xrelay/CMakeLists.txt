# pXRelay: the relay counter and rate meter (src/xrelay), and the app through InProcessComms.
moos_unit_test(test_xrelay SOURCES test_xrelay.cpp LIBS pxrelay_app LABELS unit xrelay)
