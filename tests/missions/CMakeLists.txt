# The Alpha mission end to end (missions/s1_alpha/launch.sh, and pAntler on the real fixture
# files), one CTest test per case so they run in parallel, each in its own folder, port and
# community. They need every program the mission launches (the `alpha` target, missions/).

# What every mission test shares (MissionHarness.h).
add_library(mission_harness STATIC MissionHarness.cpp FleetLaunch.cpp)
target_include_directories(mission_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mission_harness PUBLIC moos_test_support moos_test_main
                      PRIVATE project_warnings)

moos_test_executable(test_alpha_mission SOURCES test_alpha_mission.cpp LIBS mission_harness)
add_dependencies(test_alpha_mission alpha)

function(alpha_mission_test name case timeout)
  moos_add_test(${name} COMMAND test_alpha_mission --run_test=${case} --color_output=no
                --log_level=warning ${ARGN} TIMEOUT ${timeout} LABELS mission)
endfunction()

alpha_mission_test(mission_alpha_warp20 alpha_warp20 300)
alpha_mission_test(mission_alpha_warp100 alpha_warp100 180)
alpha_mission_test(mission_alpha_warp1_short alpha_warp1_short 450)
alpha_mission_test(mission_alpha_return_mid_survey alpha_return_mid_survey 400)
alpha_mission_test(mission_alpha_fixture_files alpha_fixture_files 300 NEEDS_SHARED)

# The other fixture missions (Bravo, Charlie, Delta), one CTest test each.
moos_test_executable(test_fixture_missions SOURCES test_fixture_missions.cpp LIBS mission_harness)
add_dependencies(test_fixture_missions alpha uSimMarine pMarinePID)
function(fixture_mission_test name timeout)
  moos_add_test(mission_${name} COMMAND test_fixture_missions --run_test=${name}
                --color_output=no --log_level=warning NEEDS_SHARED TIMEOUT ${timeout}
                LABELS mission)
endfunction()
fixture_mission_test(bravo 240)
fixture_mission_test(charlie 240)
fixture_mission_test(delta 240)

# Our Bravo-, Charlie- and Delta-like missions (missions/), and launch.sh's clean stop.
moos_test_executable(test_our_missions SOURCES test_our_missions.cpp LIBS mission_harness)
add_dependencies(test_our_missions alpha behaviors)
foreach(case bravo charlie delta launch_script_stops_its_mission_on_sigterm)
  moos_add_test(mission_our_${case} COMMAND test_our_missions --run_test=${case}
                --color_output=no --log_level=warning TIMEOUT 300 LABELS mission)
endforeach()

# Our missions that use the small documented apps (s1_alpha_deadman: pDeadManPost, pEchoVar).
moos_test_executable(test_app_missions SOURCES test_app_missions.cpp LIBS mission_harness)
add_dependencies(test_app_missions alpha uTimerScript pEchoVar pDeadManPost)
moos_add_test(mission_alpha_deadman COMMAND test_app_missions --run_test=alpha_deadman
              --color_output=no --log_level=warning TIMEOUT 300 LABELS mission)

# The fixture missions run as the original's reference runs were (HOW.md) and compared with
# their logs (alogcompare's library), one CTest test each.
moos_test_executable(test_reference_runs SOURCES test_reference_runs.cpp
                     LIBS mission_harness alog_compare)
add_dependencies(test_reference_runs alpha uSimMarine pMarinePID uTimerScript behaviors)
foreach(case alpha bravo charlie delta)
  moos_add_test(mission_reference_${case} COMMAND test_reference_runs --run_test=${case}
                --color_output=no --log_level=warning NEEDS_SHARED TIMEOUT 300 LABELS mission)
endforeach()
# Delta's depth is held by the pitch PID at 20 Hz on the simulator's 10 Hz, at warp 10 as the
# reference was run: 200 iterations a wall second, and its elevator limit cycle follows how
# regularly the apps are scheduled. Alongside another mission on two cores its mean depth
# came out 1 m off the original's (once in CI); on its own it holds within 0.5 m.
set_tests_properties(mission_reference_delta PROPERTIES RUN_SERIAL TRUE)

# Behavior spawning and the standby helm (guide ch. 19, 20): Echo, and Kilo with its primary
# hung and crashed, timed against the original's reference logs; one CTest test each.
moos_test_executable(test_spawn_standby_missions SOURCES test_spawn_standby_missions.cpp
                     LIBS mission_harness alog geometry moos_util)
add_dependencies(test_spawn_standby_missions alpha uSimMarine pMarinePID uTimerScript uXMS
                 uMemWatch uProcessWatch BHV_BearingLine BHV_TestFailure)
foreach(case echo kilo_hang kilo_crash)
  moos_add_test(mission_${case} COMMAND test_spawn_standby_missions --run_test=${case}
                --color_output=no --log_level=warning NEEDS_SHARED TIMEOUT 120 LABELS mission)
endforeach()

# The fixture Alpha with our pMarineViewer in it, watched and deployed from headless Chromium.
moos_test_executable(test_viewer_mission SOURCES test_viewer_mission.cpp
                     LIBS mission_harness headless_browser)
add_dependencies(test_viewer_mission alpha pMarineViewer)
moos_add_test(mission_alpha_with_viewer COMMAND test_viewer_mission --color_output=no
              --log_level=warning NEEDS_SHARED TIMEOUT 300 LABELS "mission;viewer")

# Our fleet mission (missions/m1_fleet): a shoreside and two vehicles linked by pShare and the
# uField brokers.
moos_test_executable(test_fleet_mission SOURCES test_fleet_mission.cpp LIBS mission_harness)
add_dependencies(test_fleet_mission alpha nsplug pShare pShareHub pHostInfo uFldNodeBroker
                 uFldShoreBroker uTimerScript)
moos_add_test(mission_fleet COMMAND test_fleet_mission --color_output=no --log_level=warning
              TIMEOUT 300 LABELS mission)

# The original's Berta fleet (m2_berta) as shipped, by its own launch.sh in a network
# namespace of its own (fixed ports).
moos_test_executable(test_berta_fleet SOURCES test_berta_fleet.cpp LIBS mission_harness)
add_dependencies(test_berta_fleet alpha behaviors nsplug pickpos ktm pShare pHostInfo
                 uFldNodeBroker uFldShoreBroker uFldNodeComms uTimerScript uProcessWatch
                 pRealm uLoadWatch uMemWatch pMarineViewer)
moos_add_test(mission_berta_as_shipped COMMAND test_berta_fleet --color_output=no
              --log_level=warning NEEDS_SHARED TIMEOUT 300 LABELS mission)

# The contact side's missions (tests/missions/test_contact_missions.cpp): our COLREGS
# mission (missions/m3_colregs), and the original's Berta without its white_list by its own
# launch.sh in a network namespace (tests/missions/FleetLaunch).
moos_test_executable(test_contact_missions SOURCES test_contact_missions.cpp
                     LIBS mission_harness contacts)
add_dependencies(test_contact_missions alpha behaviors pShare pShareHub pHostInfo uFldNodeBroker
                 uFldShoreBroker uFldNodeComms uTimerScript nsplug pContactMgrV20
                 uFldCollisionDetect pickpos ktm uProcessWatch pRealm uLoadWatch uMemWatch)
moos_add_test(mission_colregs COMMAND test_contact_missions --run_test=colregs --color_output=no
              --log_level=warning TIMEOUT 300 LABELS mission)
moos_add_test(mission_berta_encounters COMMAND test_contact_missions --run_test=berta_nowhitelist
              --color_output=no --log_level=message NEEDS_SHARED TIMEOUT 400 LABELS mission)

# Obstacles: our single-vehicle field (missions/s1_alpha_obstacles) and the original's Bo-Alpha
# fleet from its own scripts in a network namespace; one CTest test each.
moos_test_executable(test_obstacle_missions SOURCES test_obstacle_missions.cpp
                     LIBS mission_harness)
add_dependencies(test_obstacle_missions alpha behaviors gen_obstacles uFldObstacleSim
                 pObstacleMgr uFldCollObDetect uSimMarine pMarinePID pShare pHostInfo
                 uFldShoreBroker uFldNodeBroker uFldNodeComms uFldCollisionDetect
                 pContactMgrV20 uLoadWatch uProcessWatch pRealm uTimerScript nsplug pickpos
                 ktm pMarineViewer uXMS)
moos_add_test(mission_alpha_obstacles COMMAND test_obstacle_missions --run_test=alpha_obstacles
              --color_output=no --log_level=message TIMEOUT 300 LABELS mission)
moos_add_test(mission_bo_alpha COMMAND test_obstacle_missions --run_test=bo_alpha
              --color_output=no --log_level=message NEEDS_SHARED TIMEOUT 420 LABELS mission)

# Lock-step time (docs/lockstep.md): Alpha rerun gives the same log, in a few seconds; a slow
# app (uClientTestApp sleeping in Iterate) changes the wall time only.
moos_test_executable(test_lockstep_missions SOURCES test_lockstep_missions.cpp LIBS mission_harness)
add_dependencies(test_lockstep_missions alpha uClientTestApp)
foreach(case alpha_twice_writes_the_same_log alpha_takes_under_10_seconds
        a_slow_app_changes_only_the_wall_time)
  moos_add_test(mission_lockstep_${case} COMMAND test_lockstep_missions --run_test=${case}
                --color_output=no --log_level=warning TIMEOUT 300 LABELS "mission;lockstep")
endforeach()
# A wall-time figure: measured with no other test running beside it.
set_tests_properties(mission_lockstep_alpha_takes_under_10_seconds PROPERTIES RUN_SERIAL TRUE)

# pMissionMatrix (docs/pmissionmatrix.md): 8 lock-step Alphas 4 at a time, half failing; and
# two of the original's Berta fleets side by side in network namespaces (NEEDS_SHARED).
moos_test_executable(test_matrix_missions SOURCES test_matrix_missions.cpp LIBS mission_harness)
add_dependencies(test_matrix_missions alpha pMissionMatrix)
moos_add_test(mission_matrix_alpha COMMAND test_matrix_missions --color_output=no
              --log_level=warning TIMEOUT 300 LABELS "mission;matrix")
moos_test_executable(test_matrix_fixture SOURCES test_matrix_fixture.cpp
                     LIBS mission_harness missionmatrix)
add_dependencies(test_matrix_fixture alpha pMissionMatrix uQueryDB ktm nsplug pickpos pShare
                 pHostInfo uFldNodeBroker uFldShoreBroker uFldNodeComms uTimerScript
                 uProcessWatch pRealm uLoadWatch uMemWatch uSimMarine pMarinePID behaviors)
moos_add_test(mission_matrix_berta COMMAND test_matrix_fixture --color_output=no
              --log_level=warning NEEDS_SHARED TIMEOUT 300 LABELS "mission;matrix")
