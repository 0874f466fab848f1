# pLogger end to end: a MOOSDB on a free port, pLogger on a .moos file in a temporary
# folder, known streams from wire clients, then SIGTERM/SIGINT and a look at the files.
moos_unit_test(test_plogger SOURCES test_plogger.cpp LIBS moos_test_support moos_logger
               LABELS "integration;logger" TIMEOUT 180)
add_dependencies(test_plogger MOOSDB pLogger)
