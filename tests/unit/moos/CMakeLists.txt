moos_unit_test(test_wire_codec SOURCES test_wire_codec.cpp LIBS moos_wire LABELS unit)
moos_unit_test(test_wire_vectors SOURCES test_wire_vectors.cpp LIBS moos_wire NEEDS_SHARED
  LABELS unit)
