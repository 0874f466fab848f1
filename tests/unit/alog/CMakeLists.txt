foreach(unit alog_entry alog_reader alog_format number_format name_pattern alog_grepper
             alog_scanner alog_clipper alog_remover alog_sorter alog_catenator alog_splitter
             alog_parer iter_gap_analyzer collision_tally helm_reporter xy_averager
             mission_hash_report alog_format_fixtures tool_command_line alog_number alog_evaluation)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS alog LABELS unit)
endforeach()
