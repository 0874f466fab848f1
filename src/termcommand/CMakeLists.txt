# uTermCommand's table of pre-set pokes and its prompt (users guide ch. 62), free of MOOS and
# terminals so it is unit-tested on its own.
add_library(termcommand STATIC TermCommands.cpp)
target_include_directories(termcommand PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(termcommand PUBLIC moos_scope moos_util PRIVATE project_warnings)
