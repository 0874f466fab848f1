# Wire-protocol benchmark of a MOOSDB (ours by default, any with --host/--port).
add_executable(moosdb_bench moosdb_bench.cpp BenchClient.cpp ByteRelay.cpp)
target_link_libraries(moosdb_bench PRIVATE moos_test_support moos_wire Threads::Threads
                                           project_warnings)
add_dependencies(moosdb_bench MOOSDB)
# A short smoke run keeps the benchmark working; the figures come from a full run.
moos_add_test(moosdb_bench_quick COMMAND moosdb_bench --quick TIMEOUT 120 LABELS bench moosdb)
