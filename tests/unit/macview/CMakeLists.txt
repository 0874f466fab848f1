# uMACView's panes (src/macview).
moos_unit_test(test_macview_panes SOURCES test_macview_panes.cpp LIBS macview LABELS unit appcastview)
