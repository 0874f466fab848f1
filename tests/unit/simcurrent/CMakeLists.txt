# uSimCurrent: the current field file and lookup, and the app through InProcessComms.
moos_unit_test(test_current_field SOURCES test_current_field.cpp LIBS current_field
               LABELS unit simcurrent)
moos_unit_test(test_usimcurrent_app SOURCES test_usimcurrent_app.cpp LIBS usimcurrent_app
               LABELS unit simcurrent)
moos_unit_test(test_usimcurrent_fixtures SOURCES test_usimcurrent_fixtures.cpp
               LIBS usimcurrent_app NEEDS_SHARED LABELS unit simcurrent)
