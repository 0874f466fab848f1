# uLoadWatch: thresholds, breaches and statistics (src/loadwatch), and the app through
# InProcessComms.
moos_unit_test(test_loadwatch SOURCES test_loadwatch.cpp LIBS uloadwatch_app moos_test_support
               LABELS unit loadwatch)
