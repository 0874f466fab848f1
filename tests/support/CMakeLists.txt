# Shared helpers for integration tests and benchmarks: child processes, a MOOSDB on a free
# port, a blocking wire-level client, network namespaces, and out-of-tree CMake builds in a
# scratch folder.
add_library(moos_test_support STATIC TestProcess.cpp MOOSDBProcess.cpp WireTestClient.cpp
                                     NetNamespace.cpp OutOfTreeBuild.cpp)
target_include_directories(moos_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_test_support PUBLIC moos_wire moos_util PRIVATE project_warnings)
# The original MOOSDB's recorded behaviour served to one client (wire vectors).
target_sources(moos_test_support PRIVATE RecordedMOOSDB.cpp)
# A named community's MOOSDB and a mission file for its apps.
target_sources(moos_test_support PRIVATE CommunityMission.cpp)
# A lock-step participant over the wire that decides when the clock moves.
target_sources(moos_test_support PRIVATE LockStepDriver.cpp)
# A helm holding this build's behavior plugins, for behavior tests.
add_library(helm_test_support STATIC PluginHelm.cpp)
target_include_directories(helm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helm_test_support PUBLIC helm PRIVATE project_warnings)
