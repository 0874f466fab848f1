# The console viewers' terminal pieces (src/console).
moos_unit_test(test_session_name SOURCES test_session_name.cpp LIBS console LABELS unit console)
