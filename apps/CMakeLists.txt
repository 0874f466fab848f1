add_subdirectory(aloggrep)
