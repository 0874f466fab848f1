add_subdirectory(nsplug)
add_subdirectory(aloggrep)
add_subdirectory(alogscan)
add_subdirectory(alogclip)
