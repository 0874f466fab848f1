# Lock-step benchmarks (docs/benchmarks.md, "Lock-step"): the round trip of a lock-step
# MOOSDB and its apps; Alpha in lock-step and the mission matrix are timed by
# lockstep_bench.sh (with the replay of a 1 GB log by uPlayback).
add_executable(lockstep_rounds_bench lockstep_rounds_bench.cpp)
target_link_libraries(lockstep_rounds_bench PRIVATE live_mission moos_util project_warnings)
add_dependencies(lockstep_rounds_bench MOOSDB pEchoVar)
moos_add_test(lockstep_rounds_bench_quick COMMAND lockstep_rounds_bench --quick TIMEOUT 120
              LABELS "bench;lockstep")
# The script's quick run (one lock-step Alpha, two matrix runs at K = 2, a 20 MB replay) keeps
# it working.
moos_add_test(lockstep_bench_quick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lockstep_bench.sh --quick
              TIMEOUT 300 LABELS "bench;lockstep")
