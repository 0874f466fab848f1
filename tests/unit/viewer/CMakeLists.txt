moos_unit_test(test_viewer_commands SOURCES test_viewer_commands.cpp LIBS marineviewer_app
               LABELS unit viewer)
moos_unit_test(test_viewer_app SOURCES test_viewer_app.cpp LIBS marineviewer_app moos_client
               LABELS unit viewer)
# Every pMarineViewer block of the original's missions (../shared/fixtures) is accepted.
moos_unit_test(test_viewer_fixture_configs SOURCES test_viewer_fixture_configs.cpp
               LIBS marineviewer_app moos_client moos_config NEEDS_SHARED LABELS unit viewer)
