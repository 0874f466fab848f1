# uTermCommand on a pseudo-terminal against a MOOSDB of the test's own.
moos_unit_test(test_utermcommand_live SOURCES test_utermcommand_live.cpp
               ${CMAKE_SOURCE_DIR}/tests/integration/tools/PtyProcess.cpp
               LIBS live_mission util LABELS "integration;termcommand" TIMEOUT 60)
target_include_directories(test_utermcommand_live PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/tools)
add_dependencies(test_utermcommand_live MOOSDB uTermCommand)
