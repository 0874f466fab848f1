# uLoadWatch's logic (users guide ch. 51): per-app gap thresholds, forgiven offenses, breaches
# and near breaches, and the gap/length statistics. apps/uLoadWatch wires it to MOOS.
add_library(loadwatch STATIC LoadWatch.cpp)
target_include_directories(loadwatch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loadwatch PUBLIC moos_util PRIVATE project_warnings)
