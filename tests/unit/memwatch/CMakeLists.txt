# uMemWatch: watch lists, pids and sampling (src/memwatch) with a stand-in reader, and the
# app through InProcessComms with the fixture missions' blocks.
moos_unit_test(test_memwatch SOURCES test_memwatch.cpp LIBS umemwatch_app moos_test_support
               LABELS unit memwatch)
