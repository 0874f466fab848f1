add_executable(uXMS main.cpp XMS.cpp ConsoleInput.cpp)
target_link_libraries(uXMS PRIVATE moos_appcast moos_scope project_warnings)
