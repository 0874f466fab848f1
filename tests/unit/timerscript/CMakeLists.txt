# The uTimerScript engine with a fake clock (src/timerscript), and the app class through
# InProcessComms (apps/uTimerScript): no MOOSDB.
moos_unit_test(test_timerscript_parts SOURCES test_timerscript_parts.cpp LIBS timerscript
               LABELS unit timerscript)
moos_unit_test(test_timerscript_engine SOURCES test_timerscript_engine.cpp LIBS timerscript
               LABELS unit timerscript)
moos_unit_test(test_utimerscript_app SOURCES test_utimerscript_app.cpp LIBS utimerscript_app
               LABELS unit timerscript)
moos_unit_test(test_utimerscript_fixtures SOURCES test_utimerscript_fixtures.cpp
               LIBS utimerscript_app NEEDS_SHARED LABELS unit timerscript)
