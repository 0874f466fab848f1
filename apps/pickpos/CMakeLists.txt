add_executable(pickpos main.cpp)
target_compile_definitions(pickpos PRIVATE MOOSIVP_VERSION="${PROJECT_VERSION}")
target_link_libraries(pickpos PRIVATE pickpos_lib project_warnings)
