# pLogger at 100,000 messages/s through a real MOOSDB (docs/benchmarks.md, "pLogger").
add_executable(plogger_bench plogger_bench.cpp)
target_link_libraries(plogger_bench PRIVATE moos_test_support moos_wire project_warnings)
add_dependencies(plogger_bench MOOSDB pLogger)
# A short run keeps the benchmark working; the figures come from a full 60 s run.
moos_add_test(plogger_bench_quick COMMAND plogger_bench --quick TIMEOUT 120 LABELS bench logger)
