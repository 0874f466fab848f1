# The uTimerScript engine (users guide ch. 48): event parsing, random values, value macros
# and arithmetic, and the script clock. Free of MOOS so it is unit-tested with a fake clock.
add_library(timerscript STATIC
  ScriptEvent.cpp
  ScriptRandomVar.cpp
  TimeRange.cpp
  TimerScript.cpp
  ValueExpansion.cpp)
target_include_directories(timerscript PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(timerscript PUBLIC mission_control moos_util PRIVATE project_warnings)
