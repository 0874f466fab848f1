# The app class is a library of its own so that unit tests can drive it through
# InProcessComms (tests/unit/logger/test_plogger_app.cpp).
add_library(plogger_app STATIC PLogger.cpp)
target_include_directories(plogger_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(plogger_app PUBLIC moos_logger moos_app PRIVATE project_warnings)

add_executable(pLogger main.cpp ShutdownSignals.cpp)
target_link_libraries(pLogger PRIVATE plogger_app Threads::Threads project_warnings)
