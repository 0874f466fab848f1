# ktm's logic: the process table from /proc, which processes belong to the runs of a
# folder, and stopping them in order.
add_library(ktm_lib STATIC ProcessTable.cpp MissionRun.cpp RunStopper.cpp)
target_include_directories(ktm_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ktm_lib PUBLIC moos_util PRIVATE project_warnings)
