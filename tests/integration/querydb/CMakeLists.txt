# uQueryDB against a real MOOSDB (docs/uquerydb.md), as mission scripts run it.
moos_unit_test(test_uquerydb_live SOURCES test_uquerydb_live.cpp LIBS live_mission
               LABELS "integration;querydb" TIMEOUT 120)
add_dependencies(test_uquerydb_live MOOSDB uQueryDB uPokeDB)
