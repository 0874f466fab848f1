# uPlayback's logic (docs/uplayback.md): the log in time order, filters, .blog values, the
# replay clock, commands, and a session driven on a test clock.
moos_unit_test(test_playback SOURCES test_playback.cpp LIBS playback LABELS "unit;playback")
