# Unit tests of the client bookkeeping, the CMOOSApp framework and appcasting; app logic is
# driven through InProcessComms, so no MOOSDB is involved.
moos_unit_test(test_subscription_set SOURCES test_subscription_set.cpp LIBS moos_client
               LABELS "unit;moosapp")
moos_unit_test(test_skew_estimator SOURCES test_skew_estimator.cpp LIBS moos_client
               LABELS "unit;moosapp")
moos_unit_test(test_param_table SOURCES test_param_table.cpp LIBS moos_app LABELS "unit;moosapp")
moos_unit_test(test_app_command_line SOURCES test_app_command_line.cpp LIBS moos_app
               LABELS "unit;moosapp")
moos_unit_test(test_moos_app SOURCES test_moos_app.cpp LIBS moos_app LABELS "unit;moosapp")
moos_unit_test(test_lockstep_inbox SOURCES test_lockstep_inbox.cpp LIBS moos_app
               LABELS "unit;moosapp;lockstep")
moos_unit_test(test_appcast SOURCES test_appcast.cpp LIBS moos_appcast LABELS "unit;moosapp")
moos_unit_test(test_appcast_request SOURCES test_appcast_request.cpp LIBS moos_appcast
               LABELS "unit;moosapp")
moos_unit_test(test_appcasting_app SOURCES test_appcasting_app.cpp LIBS moos_appcast
               LABELS "unit;moosapp")
# The original's APPCAST values (../shared samples and fixture logs) through our codec.
moos_unit_test(test_appcast_originals SOURCES test_appcast_originals.cpp
               LIBS moos_appcast Boost::iostreams NEEDS_SHARED LABELS "unit;moosapp")
