# ktm with two real runs (pAntler, MOOSDB, uProcessWatch) of the same user in two folders.
moos_unit_test(test_ktm SOURCES test_ktm.cpp LIBS mission_harness LABELS "integration;ktm"
               TIMEOUT 180)
add_dependencies(test_ktm ktm pAntler MOOSDB uProcessWatch)
