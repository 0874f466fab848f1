add_subdirectory(alog)
add_subdirectory(moosdb)
