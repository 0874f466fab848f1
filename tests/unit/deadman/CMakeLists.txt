# pDeadManPost: the heartbeat timer (src/deadman), and the app through InProcessComms.
moos_unit_test(test_deadman_timer SOURCES test_deadman_timer.cpp LIBS deadman
               LABELS unit deadman)
moos_unit_test(test_pdeadmanpost_app SOURCES test_pdeadmanpost_app.cpp LIBS pdeadmanpost_app moos_test_support
               LABELS unit deadman)
