# The IvP solver and build-tool benchmark: a plain program, not a ctest test.
add_executable(bench_ivp_solver ../bench_ivp_solver.cpp)
target_link_libraries(bench_ivp_solver PRIVATE ivpbuild project_warnings)
