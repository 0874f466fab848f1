add_executable(gen_obstacles main.cpp)
target_compile_definitions(gen_obstacles PRIVATE MOOSIVP_VERSION="${PROJECT_VERSION}")
target_link_libraries(gen_obstacles PRIVATE obstacles project_warnings)
