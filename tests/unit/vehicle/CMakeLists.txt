# App-level tests of the vehicle-in-the-loop apps, driven through InProcessComms.
moos_unit_test(test_usimmarine_app SOURCES test_usimmarine_app.cpp LIBS usimmarine_app
               LABELS unit vehicle)
moos_unit_test(test_pmarinepid_app SOURCES test_pmarinepid_app.cpp LIBS pmarinepid_app
               LABELS unit vehicle)
moos_unit_test(test_pnodereporter_app SOURCES test_pnodereporter_app.cpp LIBS pnodereporter_app
               LABELS unit vehicle)
moos_unit_test(test_alpha_blocks SOURCES test_alpha_blocks.cpp
               LIBS usimmarine_app pmarinepid_app pnodereporter_app LABELS unit vehicle
               NEEDS_SHARED)
moos_unit_test(test_depth_loop SOURCES test_depth_loop.cpp LIBS marine_sim marine_pid
               LABELS unit vehicle)
