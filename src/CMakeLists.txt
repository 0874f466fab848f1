add_subdirectory(util)
add_subdirectory(config)
add_subdirectory(moos)
add_subdirectory(alog)
