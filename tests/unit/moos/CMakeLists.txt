moos_unit_test(test_wire_codec SOURCES test_wire_codec.cpp LIBS moos_wire LABELS unit)
