moos_unit_test(test_node_record SOURCES test_node_record.cpp LIBS node_report LABELS unit nodereport)
moos_unit_test(test_node_reporter SOURCES test_node_reporter.cpp LIBS node_report
               LABELS unit nodereport)
moos_unit_test(test_platform_report SOURCES test_platform_report.cpp LIBS node_report
               LABELS unit nodereport)
