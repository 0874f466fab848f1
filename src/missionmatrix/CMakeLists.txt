# pMissionMatrix (docs/pmissionmatrix.md): the plan of runs, how each is started and what it
# came to, the results table and the progress line; unit-tested without missions.
add_library(missionmatrix STATIC MatrixPlan.cpp RunLaunch.cpp RunOutcome.cpp ResultTable.cpp
                                 ProgressBar.cpp ChildProcess.cpp MatrixRunner.cpp)
target_include_directories(missionmatrix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(missionmatrix PUBLIC alog moos_util PRIVATE project_warnings)
