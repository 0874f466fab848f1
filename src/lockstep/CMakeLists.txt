# Lock-step time (docs/lockstep.md): the mission file's settings, read by the MOOSDB and by
# every app, and the DB's clock schedule (no sockets, unit-tested directly).
add_library(moos_lockstep STATIC LockStepSettings.cpp LockStepSchedule.cpp)
target_include_directories(moos_lockstep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_lockstep PUBLIC moos_config moos_util PRIVATE project_warnings)
