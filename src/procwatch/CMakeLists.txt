# uProcessWatch's watch list (users guide ch. 50): which processes are watched, their presence
# from DB_CLIENTS, excuses, CPU loads and the summaries. apps/uProcessWatch wires it to MOOS.
add_library(procwatch STATIC ProcessWatch.cpp WatchPattern.cpp)
target_include_directories(procwatch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(procwatch PUBLIC moos_util PRIVATE project_warnings)
