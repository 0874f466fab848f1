add_executable(ktm main.cpp)
target_compile_definitions(ktm PRIVATE MOOSIVP_VERSION="${PROJECT_VERSION}")
target_link_libraries(ktm PRIVATE ktm_lib antler moos_config project_warnings)
