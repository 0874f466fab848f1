add_subdirectory(alog)
