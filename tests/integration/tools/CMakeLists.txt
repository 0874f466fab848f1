# The scoping tools driven as a user drives them: a MOOSDB on a free port, uPokeDB and uXMS
# as child processes (uXMS also through a pseudo-terminal).
foreach(t test_upokedb)
  moos_unit_test(${t} SOURCES ${t}.cpp LIBS moos_test_support LABELS "integration;tools"
                 TIMEOUT 120)
  add_dependencies(${t} MOOSDB uPokeDB)
endforeach()
