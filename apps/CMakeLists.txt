add_subdirectory(nsplug)
add_subdirectory(aloggrep)
add_subdirectory(alogscan)
