moos_unit_test(test_db_core SOURCES test_db_core.cpp LIBS moos_db_core LABELS unit)
moos_unit_test(test_client_outbox SOURCES test_client_outbox.cpp LIBS moos_db_core LABELS unit)
moos_unit_test(test_byte_size SOURCES test_byte_size.cpp LIBS moos_db_core LABELS unit)
