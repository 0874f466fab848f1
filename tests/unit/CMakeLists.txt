add_subdirectory(util)
add_subdirectory(moos)
add_subdirectory(config)
add_subdirectory(alog)
