add_executable(uXMS main.cpp XMS.cpp)
target_link_libraries(uXMS PRIVATE moos_appcast moos_scope console project_warnings)
