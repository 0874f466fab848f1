# pShare benchmark: messages per second and latency between two communities (udpm, tcpq,
# across a veth pair), a raw LCM baseline, and a shoreside under 50 simulated vehicles.
add_executable(share_bench share_bench.cpp)
target_include_directories(share_bench PRIVATE ${LCM_INCLUDE_DIR})
target_link_libraries(share_bench PRIVATE share_test_support moos_share_net ${LCM_LIBRARY}
                                          Threads::Threads project_warnings)
add_dependencies(share_bench MOOSDB pShare pShareHub)
# A short smoke run keeps the benchmark working; the figures come from a full run.
moos_add_test(share_bench_quick COMMAND share_bench --quick TIMEOUT 180 LABELS bench share)
