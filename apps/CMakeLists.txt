add_subdirectory(aloggrep)
add_subdirectory(alogscan)
