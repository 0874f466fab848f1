# pEchoVar: the echo/flip engine (src/echovar), and the app through InProcessComms.
moos_unit_test(test_echovar SOURCES test_echovar.cpp LIBS echovar LABELS unit echovar)
moos_unit_test(test_pechovar_app SOURCES test_pechovar_app.cpp LIBS pechovar_app moos_test_support
               LABELS unit echovar)
