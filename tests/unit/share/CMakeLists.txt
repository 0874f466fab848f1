# pShare's logic without sockets (src/share): configuration forms and errors, routing rules,
# frames, sequence bookkeeping, the LCM mapping, two cores on an in-process bus; and the app
# class through InProcessComms (apps/pShare).
moos_unit_test(test_share_config SOURCES test_share_config.cpp LIBS moos_share LABELS unit share)
moos_unit_test(test_share_rules SOURCES test_share_rules.cpp LIBS moos_share LABELS unit share)
moos_unit_test(test_share_frame SOURCES test_share_frame.cpp LIBS moos_share LABELS unit share)
moos_unit_test(test_share_core SOURCES test_share_core.cpp LIBS moos_share LABELS unit share)
moos_unit_test(test_pshare_app SOURCES test_pshare_app.cpp LIBS pshare_app LABELS unit share)
