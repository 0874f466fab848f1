# pickpos's options and picks (src/pickpos).
foreach(unit pickpos_options pickpos)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS pickpos_lib geometry LABELS unit pickpos)
endforeach()
