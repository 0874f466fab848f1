# The small documented apps as a user runs them: a MOOSDB of the test's own on a free port,
# the app(s) as child processes, a wire client watching (one test executable per app).
add_library(live_mission STATIC LiveMission.cpp)
target_include_directories(live_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(live_mission PUBLIC moos_test_support PRIVATE project_warnings)

function(small_app_test name)
  cmake_parse_arguments(T "" "" "APPS;LIBS" ${ARGN})
  moos_unit_test(${name} SOURCES ${name}.cpp LIBS live_mission ${T_LIBS}
                 LABELS "integration;small_apps" TIMEOUT 120)
  add_dependencies(${name} MOOSDB ${T_APPS})
endfunction()

small_app_test(test_echovar_live APPS pEchoVar)
small_app_test(test_deadman_live APPS pDeadManPost)
small_app_test(test_searchgrid_live APPS pSearchGrid LIBS searchgrid)
small_app_test(test_xrelay_live APPS pXRelay)
small_app_test(test_loadwatch_live APPS uLoadWatch)
small_app_test(test_memwatch_live APPS uMemWatch LIBS moos_app)
small_app_test(test_say_live APPS iSay)
