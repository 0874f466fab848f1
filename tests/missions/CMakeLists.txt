# The Alpha mission end to end (missions/s1_alpha/launch.sh, and pAntler on the real fixture
# files), one CTest test per case so they run in parallel, each in its own folder, port and
# community. They need every program the mission launches.
set(ALPHA_MISSION_PROGRAMS MOOSDB pAntler pLogger uSimMarineV22 pMarinePIDV22 pHelmIvP
    pMissionHash pMissionEval pAutoPoke uMayFinish uPokeDB aloggrep)
foreach(p pNodeReporter BHV_Waypoint)
  if(TARGET ${p})
    list(APPEND ALPHA_MISSION_PROGRAMS ${p})
  endif()
endforeach()

# What every mission test shares (MissionHarness.h).
add_library(mission_harness STATIC MissionHarness.cpp)
target_include_directories(mission_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mission_harness PUBLIC moos_test_support Boost::unit_test_framework
                      PRIVATE project_warnings)
target_compile_definitions(mission_harness PUBLIC BOOST_TEST_DYN_LINK)

add_executable(test_alpha_mission test_alpha_mission.cpp)
target_link_libraries(test_alpha_mission PRIVATE mission_harness project_warnings)
set_target_properties(test_alpha_mission PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/tests)
add_dependencies(test_alpha_mission ${ALPHA_MISSION_PROGRAMS})

function(alpha_mission_test name case timeout)
  add_test(NAME ${name} COMMAND test_alpha_mission --run_test=${case} --color_output=no
           --log_level=warning)
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "mission"
    ENVIRONMENT "MOOSIVP_BIN=${CMAKE_BINARY_DIR}/bin;MOOSIVP_SOURCE=${CMAKE_SOURCE_DIR};MOOSIVP_SHARED=${CMAKE_SOURCE_DIR}/../shared")
endfunction()

alpha_mission_test(mission_alpha_warp20 alpha_warp20 300)
alpha_mission_test(mission_alpha_warp100 alpha_warp100 180)
alpha_mission_test(mission_alpha_warp1_short alpha_warp1_short 450)
alpha_mission_test(mission_alpha_return_mid_survey alpha_return_mid_survey 400)
alpha_mission_test(mission_alpha_fixture_files alpha_fixture_files 300)

# The other fixture missions (Bravo, Charlie, Delta), one CTest test each.
add_executable(test_fixture_missions test_fixture_missions.cpp)
target_link_libraries(test_fixture_missions PRIVATE mission_harness project_warnings)
set_target_properties(test_fixture_missions PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/tests)
add_dependencies(test_fixture_missions ${ALPHA_MISSION_PROGRAMS} uSimMarine pMarinePID)
function(fixture_mission_test name timeout)
  add_test(NAME mission_${name} COMMAND test_fixture_missions --run_test=${name}
           --color_output=no --log_level=warning)
  set_tests_properties(mission_${name} PROPERTIES TIMEOUT ${timeout} LABELS "mission"
    ENVIRONMENT "MOOSIVP_BIN=${CMAKE_BINARY_DIR}/bin;MOOSIVP_SOURCE=${CMAKE_SOURCE_DIR};MOOSIVP_SHARED=${CMAKE_SOURCE_DIR}/../shared")
endfunction()
fixture_mission_test(bravo 240)
fixture_mission_test(charlie 240)
fixture_mission_test(delta 240)
