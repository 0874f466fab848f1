# pDeadManPost's heartbeat timer (users guide ch. 59): when the deadflags are due under each
# post policy. apps/pDeadManPost wires it to MOOS.
add_library(deadman STATIC DeadManTimer.cpp)
target_include_directories(deadman PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deadman PUBLIC moos_util PRIVATE project_warnings)
