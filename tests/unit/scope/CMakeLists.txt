foreach(unit poke_request poke_command_line poke_report text_table color_map value_layout
             history_log process_table scope scope_report console_keys xms_command_line)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS moos_scope LABELS unit)
endforeach()
