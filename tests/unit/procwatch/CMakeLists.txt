# uProcessWatch: the watch list logic, and the app through InProcessComms.
moos_unit_test(test_process_watch SOURCES test_process_watch.cpp LIBS procwatch
               LABELS unit procwatch)
moos_unit_test(test_uprocesswatch_app SOURCES test_uprocesswatch_app.cpp LIBS uprocesswatch_app
               LABELS unit procwatch)
moos_unit_test(test_uprocesswatch_fixtures SOURCES test_uprocesswatch_fixtures.cpp
               LIBS uprocesswatch_app NEEDS_SHARED LABELS unit procwatch)
