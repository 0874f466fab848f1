# uTimerScript against a real MOOSDB at time warp 10: the posts arrive at the script's times.
moos_unit_test(test_timerscript_integration SOURCES test_timerscript_integration.cpp
               LIBS moos_test_support LABELS "integration;timerscript" TIMEOUT 60)
add_dependencies(test_timerscript_integration MOOSDB uTimerScript)
