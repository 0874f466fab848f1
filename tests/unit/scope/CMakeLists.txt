foreach(unit poke_request poke_command_line poke_report)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS moos_scope LABELS unit)
endforeach()
