foreach(unit alog_entry alog_reader alog_format number_format name_pattern alog_grepper
             alog_scanner alog_clipper)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS alog LABELS unit)
endforeach()
