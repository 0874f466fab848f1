# Lock-step benchmarks (docs/benchmarks.md, "Lock-step"): the round trip of a lock-step
# MOOSDB and its apps; Alpha in lock-step and the mission matrix are timed by
# lockstep_bench.sh.
add_executable(lockstep_rounds_bench lockstep_rounds_bench.cpp)
target_link_libraries(lockstep_rounds_bench PRIVATE live_mission moos_util project_warnings)
add_dependencies(lockstep_rounds_bench MOOSDB pEchoVar)
moos_add_test(lockstep_rounds_bench_quick COMMAND lockstep_rounds_bench --quick TIMEOUT 120
              LABELS "bench;lockstep")
