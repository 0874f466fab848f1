# Helm iteration time, mail in to decision out, with this build's behavior plugins: a plain
# program printing key=value lines, not a ctest test.
add_executable(bench_helm bench_helm.cpp)
target_link_libraries(bench_helm PRIVATE helm project_warnings)
target_compile_definitions(bench_helm PRIVATE MOOSIVP_SHARED_DIR="${MOOSIVP_SHARED_DIR}")
add_dependencies(bench_helm behaviors)
