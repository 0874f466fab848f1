foreach(unit log_request log_folder_name log_folder wildcard_selector log_record_formatter
             ylog_format sync_log_table background_writer log_session gzip_logs)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS moos_logger LABELS "unit;logger")
endforeach()
# The app class itself, driven through InProcessComms.
moos_unit_test(test_plogger_app SOURCES test_plogger_app.cpp LIBS plogger_app
               LABELS "unit;logger")
