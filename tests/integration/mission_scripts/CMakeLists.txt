# The original fleet missions' launch scripts with our programs on PATH (their files come
# from ../shared; the full launch runs in a network namespace the test makes).
moos_unit_test(test_original_launch_scripts SOURCES test_original_launch_scripts.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/../tools/PtyProcess.cpp
               LIBS moos_test_support NEEDS_SHARED LABELS "integration;mission_scripts"
               TIMEOUT 300)
target_include_directories(test_original_launch_scripts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tools)
add_dependencies(test_original_launch_scripts MOOSDB pAntler nsplug pickpos uMAC pRealm
                 uProcessWatch uTimerScript pLogger ktm)
