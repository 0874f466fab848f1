# The contact side's CPU costs: helm iterations with 10 and 50 AvoidCollision behaviors, and
# the contact manager with 200 contacts at 4 Hz (docs/benchmarks.md). A program printing
# key=value lines, with a short CTest smoke run.
add_executable(bench_contacts bench_contacts.cpp)
target_link_libraries(bench_contacts PRIVATE helm contacts project_warnings)
add_dependencies(bench_contacts BHV_AvoidCollision BHV_Waypoint)
moos_add_test(bench_contacts_quick COMMAND bench_contacts --quick TIMEOUT 120 LABELS bench
              ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}")
