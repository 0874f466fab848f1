add_executable(pAntler main.cpp Community.cpp Distributed.cpp)
target_link_libraries(pAntler PRIVATE antler moos_client boost_process_v2 project_warnings)
target_compile_definitions(pAntler PRIVATE MOOSIVP_VERSION="${PROJECT_VERSION}")
