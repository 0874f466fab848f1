add_subdirectory(ivp)
add_subdirectory(moosdb)
add_subdirectory(alog)
add_subdirectory(logger)
