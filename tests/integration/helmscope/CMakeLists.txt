# uHelmScope against a live helm: a MOOSDB on a free port, pHelmIvP on a .bhv, and the scope
# on a pseudo-terminal (tests/integration/tools' PtyProcess), keys typed into it.
moos_unit_test(test_uhelmscope_live SOURCES test_uhelmscope_live.cpp
               ${CMAKE_SOURCE_DIR}/tests/integration/tools/PtyProcess.cpp
               LIBS moos_test_support util LABELS "integration;helmscope" TIMEOUT 120)
target_include_directories(test_uhelmscope_live PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/tools
                           ${CMAKE_SOURCE_DIR}/tests/integration/helm)
add_dependencies(test_uhelmscope_live MOOSDB pHelmIvP uHelmScope behaviors)
