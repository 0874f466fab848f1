# The CMOOSApp framework: lifecycle, the parameter table, the command line and _STATUS.
add_library(moos_app STATIC CMOOSApp.cpp ParamTable.cpp InterfaceTable.cpp AppCommandLine.cpp
                            MissionReader.cpp ProcessMonitor.cpp LockStepInbox.cpp)
target_include_directories(moos_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(moos_app PRIVATE MOOSIVP_VERSION="${PROJECT_VERSION}")
target_link_libraries(moos_app PUBLIC moos_client moos_config moos_lockstep moos_wire moos_util
                               PRIVATE project_warnings)
