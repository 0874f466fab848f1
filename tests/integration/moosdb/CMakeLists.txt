# Black-box tests of the MOOSDB program over the wire; each case starts its own DB on a
# kernel-chosen port, so they run in parallel.
foreach(t test_moosdb_delivery test_moosdb_clients test_moosdb_bad_peers)
  moos_unit_test(${t} SOURCES ${t}.cpp LIBS moos_test_support LABELS "integration;moosdb"
                 TIMEOUT 120)
  add_dependencies(${t} MOOSDB)
endforeach()
# Our MOOSDB against the original's clients, and our client programs against the original
# MOOSDB, as recorded in the wire vectors (../shared/spec/moos-wire-vectors).
moos_unit_test(test_moosdb_vectors SOURCES test_moosdb_vectors.cpp LIBS moos_test_support
               NEEDS_SHARED LABELS "integration;moosdb" TIMEOUT 120)
add_dependencies(test_moosdb_vectors MOOSDB)
moos_unit_test(test_clients_vs_recorded_db SOURCES test_clients_vs_recorded_db.cpp
               LIBS moos_test_support NEEDS_SHARED LABELS "integration;moosdb" TIMEOUT 120)
add_dependencies(test_clients_vs_recorded_db uXMS uPokeDB uClientTestApp)
