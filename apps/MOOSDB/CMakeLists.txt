add_executable(MOOSDB main.cpp)
target_link_libraries(MOOSDB PRIVATE moos_db_server moos_config moos_lockstep antler project_warnings)
target_compile_definitions(MOOSDB PRIVATE MOOSIVP_VERSION="${PROJECT_VERSION}")
