# uQueryDB's logic (docs/uquerydb.md): pass and fail conditions over a snapshot of the
# MOOSDB, the verdict, and the report in the original's layout; no MOOS, unit-tested directly.
add_library(querydb STATIC DBQuery.cpp)
target_include_directories(querydb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(querydb PUBLIC logic moos_util PRIVATE project_warnings)
