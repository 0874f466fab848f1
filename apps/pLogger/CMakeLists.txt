add_executable(pLogger main.cpp PLogger.cpp ShutdownSignals.cpp)
target_link_libraries(pLogger PRIVATE moos_logger moos_app Threads::Threads project_warnings)
