add_subdirectory(alog)
add_subdirectory(moosdb)
add_subdirectory(tools)
