foreach(unit alog_entry alog_reader alog_format number_format name_pattern alog_grepper
             alog_scanner alog_clipper alog_remover alog_sorter alog_catenator alog_splitter
             alog_parer iter_gap_analyzer collision_tally helm_reporter xy_averager
             mission_hash_report tool_command_line alog_number alog_evaluation)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS alog LABELS unit)
endforeach()
# gzip members as pLogger's CompressAlogs writes them (moos_logger's GzipMember).
moos_unit_test(test_gzip_decoder SOURCES test_gzip_decoder.cpp LIBS alog moos_logger LABELS unit)
# The original's logs (../shared).
moos_unit_test(test_alog_format_fixtures SOURCES test_alog_format_fixtures.cpp LIBS alog
               LABELS unit NEEDS_SHARED)
