# The app class is a library so unit tests drive it through InProcessComms.
add_library(utimerscript_app STATIC UTimerScript.cpp TimerScriptParams.cpp)
target_include_directories(utimerscript_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(utimerscript_app PUBLIC timerscript logic moos_appcast
                      PRIVATE project_warnings)

add_executable(uTimerScript main.cpp)
target_link_libraries(uTimerScript PRIVATE utimerscript_app project_warnings)
