add_executable(uPlayback main.cpp)
target_link_libraries(uPlayback PRIVATE playback moos_client moos_config project_warnings)
target_compile_definitions(uPlayback PRIVATE MOOSIVP_VERSION="${PROJECT_VERSION}")
