# uPlayback against a real MOOSDB (docs/uplayback.md): logs written by the test, and the
# original's Alpha log replayed at 10x (NEEDS_SHARED, an executable of its own).
moos_unit_test(test_playback_live SOURCES test_playback_live.cpp LIBS live_mission
               LABELS "integration;playback" TIMEOUT 120)
add_dependencies(test_playback_live MOOSDB uPlayback uPokeDB)
moos_unit_test(test_playback_fixture SOURCES test_playback_fixture.cpp LIBS live_mission alog
               NEEDS_SHARED LABELS "integration;playback" TIMEOUT 120)
add_dependencies(test_playback_fixture MOOSDB uPlayback)
