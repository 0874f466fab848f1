add_executable(nsplug main.cpp)
target_link_libraries(nsplug PRIVATE moos_config project_warnings)
