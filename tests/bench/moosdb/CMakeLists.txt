# Wire-protocol benchmark of a MOOSDB (ours by default, any with --host/--port).
add_executable(moosdb_bench moosdb_bench.cpp BenchClient.cpp ByteRelay.cpp)
target_link_libraries(moosdb_bench PRIVATE moos_test_support moos_wire Threads::Threads
                                           project_warnings)
add_dependencies(moosdb_bench MOOSDB)
# A short smoke run keeps the benchmark working; the figures come from a full run.
add_test(NAME moosdb_bench_quick COMMAND moosdb_bench --quick)
set_tests_properties(moosdb_bench_quick PROPERTIES TIMEOUT 120 LABELS "bench;moosdb"
                     ENVIRONMENT "MOOSIVP_BIN=${CMAKE_BINARY_DIR}/bin")
